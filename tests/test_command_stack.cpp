// The undo stack of the app's editing model (app/model/command_stack): commands applied,
// undone and redone, the clean marker, drags merged into one step.
#include <catch2/catch.hpp>

#include "app/model/command_stack.h"
#include "app/model/commands.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

DocumentState one_clip_state() {
    DocumentState state;
    state.clips.push_back(ClipState{"/clips/walk.bvh", {}, 0, -1});
    state.current = 0;
    return state;
}

}  // namespace

TEST_CASE("the stack applies, undoes and redoes commands in order", "[app-model][undo]") {
    DocumentState state = one_clip_state();
    CommandStack stack;
    stack.push(make_add_mark(0, 50), state);
    stack.push(make_add_mark(0, 10), state);
    stack.push(make_add_mark(0, 30), state);
    CHECK(state.clips[0].marks == std::vector<int>{10, 30, 50});
    CHECK(stack.size() == 3);
    CHECK(stack.name(2) == "Add mark at 30");

    REQUIRE(stack.undo(state));
    CHECK(state.clips[0].marks == std::vector<int>{10, 50});
    REQUIRE(stack.undo(state));
    REQUIRE(stack.undo(state));
    CHECK(state.clips[0].marks.empty());
    CHECK_FALSE(stack.undo(state));
    REQUIRE(stack.redo(state));
    REQUIRE(stack.redo(state));
    CHECK(state.clips[0].marks == std::vector<int>{10, 50});

    // A new command after undo drops what could have been redone.
    stack.push(make_remove_mark(0, 10), state);
    CHECK(state.clips[0].marks == std::vector<int>{50});
    CHECK(stack.size() == 3);
    CHECK_FALSE(stack.redo(state));
    CHECK(stack.name(2) == "Remove mark at 10");

    stack.set_position(0, state);
    CHECK(state == one_clip_state());
    stack.set_position(99, state);
    CHECK(state.clips[0].marks == std::vector<int>{50});
}

TEST_CASE("the clean marker follows save, edits and undo", "[app-model][undo]") {
    DocumentState state = one_clip_state();
    CommandStack stack;
    CHECK(stack.is_clean());
    stack.push(make_add_mark(0, 5), state);
    CHECK_FALSE(stack.is_clean());
    stack.mark_clean();
    stack.push(make_set_in_place(state, true), state);
    CHECK_FALSE(stack.is_clean());
    stack.undo(state);
    CHECK(stack.is_clean());
    stack.undo(state);
    CHECK_FALSE(stack.is_clean());
    // Branching away from the saved state loses it for good.
    stack.push(make_add_mark(0, 7), state);
    CHECK_FALSE(stack.is_clean());
    stack.undo(state);
    CHECK_FALSE(stack.is_clean());
}

TEST_CASE("a drag of one mark is one undo step", "[app-model][undo]") {
    DocumentState state = one_clip_state();
    CommandStack stack;
    stack.push(make_add_mark(0, 30), state);
    stack.push(make_add_mark(0, 90), state);
    int from = 30;
    for (const int to : {31, 33, 36, 40}) {
        stack.push(make_move_mark(0, from, to, 7), state);
        from = to;
    }
    CHECK(state.clips[0].marks == std::vector<int>{40, 90});
    CHECK(stack.size() == 3);
    CHECK(stack.name(2) == "Move mark 30 to 40");
    // Another drag (another id) is its own step, and so is a move without an id.
    stack.push(make_move_mark(0, 40, 45, 8), state);
    stack.push(make_move_mark(0, 90, 95), state);
    stack.push(make_move_mark(0, 95, 99), state);
    CHECK(stack.size() == 6);
    stack.undo(state);
    stack.undo(state);
    stack.undo(state);
    CHECK(state.clips[0].marks == std::vector<int>{40, 90});
    stack.undo(state);
    CHECK(state.clips[0].marks == std::vector<int>{30, 90});

    SECTION("a drag does not merge into the saved state") {
        stack.redo(state);
        stack.mark_clean();
        stack.push(make_move_mark(0, 40, 41, 7), state);
        CHECK(stack.size() == 4);
        CHECK(stack.is_clean() == false);
        stack.undo(state);
        CHECK(stack.is_clean());
        CHECK(state.clips[0].marks == std::vector<int>{40, 90});
    }
    SECTION("slider drags of one parameter merge, of another do not") {
        SynthesisSettings s = state.synthesis;
        for (int n : {21, 22, 25}) {
            s.neighborhood = n;
            stack.push(make_set_synthesis(state, "neighborhood", s, 3), state);
        }
        s.overlap = 11;
        stack.push(make_set_synthesis(state, "overlap", s, 3), state);
        CHECK(stack.size() == 4);  // two marks, then one step per parameter
        CHECK(state.synthesis.neighborhood == 25);
        stack.undo(state);
        CHECK(state.synthesis.overlap == 20);
        stack.undo(state);
        CHECK(state.synthesis.neighborhood == 20);
    }
}
