// tile, stride tiles (core/synth/tile.h), on CMU 07_05 and the subject-07 walks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <sstream>

#include "core/analysis/strides.h"
#include "core/io/motion_file.h"
#include "core/synth/join.h"
#include "core/synth/tile.h"
#include "support.h"

using namespace motex;

namespace {

Motion load_07(const std::string& name) {
    Result<Motion> m = load_motion(test::mocap("cmu-amc/mocapPlayer/" + name + "-walk.amc"),
                                   {test::mocap("cmu-amc/mocapPlayer/07-walk.asf")});
    REQUIRE(m.ok());
    return std::move(*m);
}

const Motion& walk_07_05() {
    static const Motion m = load_07("07_05");
    return m;
}

// Right-foot touchdowns of 07_05 (contacts at 5 cm / 0.5 m/s): strides 135-321 and 322-506.
const std::vector<int> kBoundaries0705 = {135, 322, 507};

// The method alone, as the facade calls it.
Result<MethodOutput> run_tile(const Skeleton& skeleton, const std::vector<Texture>& textures,
                              const std::vector<std::vector<Stride>>& strides, const TileParams& params) {
    RunControl control;
    return synthesize_tile(MethodInput{skeleton, textures, strides}, params, control);
}

TileParams tile_settings(std::uint64_t seed) {
    TileParams s;
    s.frames = 1500;
    s.seed = seed;
    return s;
}

std::vector<int> order_from_notes(const MethodOutput& out) {
    std::vector<int> order;
    for (const std::string& note : out.notes)
        if (note.rfind("stride order ", 0) == 0) {
            std::stringstream ss(note.substr(13));
            std::string item;
            while (std::getline(ss, item, ',')) order.push_back(std::stoi(item));
        }
    return order;
}

// Checks that output block i is stride order[i] whole: rows outside the overlaps are its
// frames in order; overlap rows (the block's last n before the next join) come from this
// stride, from the frames just before the next stride, or were blended.
void check_whole_strides(const MethodOutput& out, const std::vector<std::vector<Stride>>& strides,
                         const std::vector<int>& order, int n) {
    std::vector<std::pair<int, Stride>> all;
    for (size_t k = 0; k < strides.size(); ++k)
        for (const Stride& s : strides[k]) all.push_back({static_cast<int>(k), s});
    int row = 0;
    for (size_t i = 0; i < order.size() && row < out.values.rows(); ++i) {
        const auto& [clip, stride] = all[order[i]];
        const int end = std::min<int>(row + stride.length(), static_cast<int>(out.values.rows()));
        const bool joined_after = i + 1 < order.size() && end < out.values.rows();
        const auto& next = joined_after ? all[order[i + 1]] : all[order[i]];
        int mismatches = 0, overlap_mismatches = 0;
        for (int r = row; r < end; ++r) {
            const bool in_overlap = joined_after && r >= end - n;
            for (Eigen::Index c = 0; c < out.values.cols(); ++c) {
                const int pc = out.provenance.clip(r, c), pf = out.provenance.frame(r, c);
                const bool own = pc == clip && pf == stride.first + (r - row);
                if (!in_overlap) {
                    mismatches += !own;
                } else {
                    const bool next_before = pc == next.first && pf == next.second.first - (end - r);
                    overlap_mismatches += !(own || next_before || pc == -1);
                }
            }
        }
        CHECK(mismatches == 0);
        CHECK(overlap_mismatches == 0);
        row = end;
    }
    CHECK(row == out.values.rows());
}

}  // namespace

TEST_CASE("tile rejects bad strides and settings", "[synth][tile]") {
    const Motion& m = walk_07_05();
    const std::vector<Texture> inputs = {make_texture(m)};
    const std::vector<std::vector<Stride>> strides = {strides_from_boundaries(kBoundaries0705)};
    auto fails_with = [&](const std::vector<std::vector<Stride>>& st, const TileParams& s, const std::string& text) {
        Result<MethodOutput> r = run_tile(m.skeleton, inputs, st, s);
        REQUIRE_FALSE(r.ok());
        CHECK_THAT(r.error().message, Catch::Contains(text));
    };
    fails_with({{}}, tile_settings(1), "expected at least one whole stride");
    fails_with({}, tile_settings(1), "expected strides for 1 clips");
    fails_with({{Stride{500, 600}}}, tile_settings(1), "expected strides inside clip 1");
    TileParams s = tile_settings(1);
    s.stride_order = {0, 2};
    fails_with(strides, s, "expected stride indices in [0, 2)");
    s = tile_settings(1);
    s.frames = -3;
    fails_with(strides, s, "expected frames");
    s = tile_settings(1);
    s.overlap = -1;
    fails_with(strides, s, "expected overlap");

    Result<std::vector<std::vector<Stride>>> bad = clip_strides({m}, {{322, 135}});
    REQUIRE_FALSE(bad.ok());
    CHECK_THAT(bad.error().message, Catch::Contains("expected ascending"));
    bad = clip_strides({m}, {{135, 900}});
    REQUIRE_FALSE(bad.ok());
    CHECK_THAT(bad.error().message, Catch::Contains("in [0, 517)"));
    bad = clip_strides({m}, {{135}, {200}});
    REQUIRE_FALSE(bad.ok());
    CHECK_THAT(bad.error().message, Catch::Contains("for 1 clips"));
}

TEST_CASE("tile places whole strides of 07_05 in the given order", "[synth][tile][real]") {
    const Motion& m = walk_07_05();
    const std::vector<Texture> inputs = {make_texture(m)};
    Result<std::vector<std::vector<Stride>>> strides = clip_strides({m}, {kBoundaries0705});
    REQUIRE(strides.ok());
    REQUIRE(strides->front().size() == 2);
    TileParams s = tile_settings(5);
    s.stride_order = {1, 0, 0, 1};
    Result<MethodOutput> r = run_tile(m.skeleton, inputs, *strides, s);
    REQUIRE(r.ok());
    CHECK(r->values.rows() == 1500);
    CHECK(r->values.allFinite());
    const std::vector<int> order = order_from_notes(*r);
    // 1500 frames of 187- and 185-frame strides: 9 strides, the order repeated.
    CHECK(order == std::vector<int>{1, 0, 0, 1, 1, 0, 0, 1, 1});
    check_whole_strides(*r, *strides, order, s.overlap);
    CHECK(r->seams.size() == 8);

    // Determinism.
    Result<MethodOutput> again = run_tile(m.skeleton, inputs, *strides, s);
    REQUIRE(again.ok());
    CHECK(again->values == r->values);

    SECTION("the output walks in strides of the input's period") {
        // Right touchdowns of the synthesized walk: one per stride placed.
        const Motion out = make_motion(Texture{r->values, inputs.front().columns, m.fps, inputs.front().root_joint,
                                               inputs.front().start_position, inputs.front().start_heading},
                                       m);
        Result<std::vector<std::vector<Stride>>> found = clip_strides({out}, {});
        REQUIRE(found.ok());
        const double mean_stride = (kBoundaries0705.back() - kBoundaries0705.front()) / 2.0;
        const double expected = 1500.0 / mean_stride;  // 8.06 strides' worth of frames
        const int touchdowns = static_cast<int>(found->front().size()) + 1;
        std::printf("tile 07_05: %d right touchdowns in 1500 frames, expected about %.2f\n", touchdowns, expected);
        CHECK(std::abs(touchdowns - expected) <= 1.0);
        for (const Stride& st : found->front()) CHECK(std::abs(st.length() - mean_stride) < 0.1 * mean_stride);
    }
}

TEST_CASE("tile joins after the stride end when the next stride starts too early", "[synth][tile]") {
    const Motion& m = walk_07_05();
    const std::vector<Texture> inputs = {make_texture(m)};
    // One stride, 135..321: it repeats (nothing else to place).
    const std::vector<std::vector<Stride>> strides = {strides_from_boundaries({135, 322})};
    TileParams s = tile_settings(2);
    s.frames = 600;
    s.overlap = 150;  // more than the 135 frames before the stride; its end has 195 after it
    Result<MethodOutput> r = run_tile(m.skeleton, inputs, strides, s);
    REQUIRE(r.ok());
    // Block 1 (rows 0..186) whole; block 2 starts at 187 with the overlap on its first 150
    // rows: the stride continuing past 321 or its own first frames.
    const Provenance& p = r->provenance;
    for (int row = 0; row < 187; ++row) CHECK(p.frame(row, 0) == 135 + row);
    int continued = 0, own = 0, odd = 0;
    for (int row = 187; row < 337; ++row)
        for (Eigen::Index c = 0; c < p.frame.cols(); ++c) {
            const int f = p.frame(row, c);
            if (f == 322 + (row - 187))
                ++continued;
            else if (f == 135 + (row - 187))
                ++own;
            else if (f != -1)
                ++odd;
        }
    CHECK(odd == 0);
    CHECK(continued > 0);
    CHECK(own > 0);
    for (int row = 337; row < 374; ++row) CHECK(p.frame(row, 0) == 135 + (row - 187));
    CHECK(r->values.allFinite());
}

TEST_CASE("tile over all subject-07 walks: random order, continuous", "[synth][tile][real]") {
    std::vector<Motion> clips;
    for (const char* name : {"07_01", "07_02", "07_04", "07_05", "07_06", "07_07", "07_08", "07_09", "07_10"})
        clips.push_back(load_07(name));
    std::vector<Texture> inputs;
    for (const Motion& c : clips) inputs.push_back(make_texture(c));
    Result<std::vector<std::vector<Stride>>> strides = clip_strides(clips, {});
    REQUIRE(strides.ok());
    int total = 0;
    for (const auto& s : *strides) total += static_cast<int>(s.size());
    REQUIRE(total >= 8);
    const TileParams s = tile_settings(9);
    Result<MethodOutput> r = run_tile(clips.front().skeleton, inputs, *strides, s);
    REQUIRE(r.ok());
    CHECK(r->values.rows() == s.frames);
    CHECK(r->values.allFinite());
    const std::vector<int> order = order_from_notes(*r);
    REQUIRE(order.size() >= 2);
    for (size_t i = 1; i < order.size(); ++i) CHECK(order[i] != order[i - 1]);
    check_whole_strides(*r, *strides, order, s.overlap);
    Result<MethodOutput> other = run_tile(clips.front().skeleton, inputs, *strides, tile_settings(10));
    REQUIRE(other.ok());
    CHECK(order_from_notes(*other) != order);

    // Rotation channels: no step above twice the largest step of any input (see test_synth_patch).
    Eigen::RowVectorXd limit = Eigen::RowVectorXd::Zero(inputs.front().column_count());
    for (const Texture& t : inputs)
        limit = limit.cwiseMax(2.0 *
                               (t.values.bottomRows(t.frame_count() - 2) - t.values.middleRows(1, t.frame_count() - 2))
                                   .cwiseAbs()
                                   .colwise()
                                   .maxCoeff());
    const TextureMatrix steps = (r->values.bottomRows(s.frames - 1) - r->values.topRows(s.frames - 1)).cwiseAbs();
    int over = 0;
    for (Eigen::Index c = 0; c < steps.cols(); ++c)
        if (inputs.front().columns[c].is_angle) over += (steps.col(c).array() > limit[c] + 1e-9).count();
    CHECK(over == 0);

    // Figures for the report: the largest weighted step around each seam against the inputs'.
    const Eigen::RowVectorXd w = texture_column_weights(inputs);
    auto row_step = [&](const TextureMatrix& v, Eigen::Index at) {
        return ((v.row(at) - v.row(at - 1)).array() * w.array()).matrix().norm();
    };
    std::vector<double> input_steps, seam_steps;
    for (const Texture& t : inputs)
        for (Eigen::Index r2 = 2; r2 < t.values.rows(); ++r2) input_steps.push_back(row_step(t.values, r2));
    for (int f : r->seams) {
        double worst = 0.0;
        for (int r2 = std::max(1, f - s.overlap); r2 < std::min(s.frames, f + s.overlap); ++r2)
            worst = std::max(worst, row_step(r->values, r2));
        seam_steps.push_back(worst);
    }
    std::sort(input_steps.begin(), input_steps.end());
    std::sort(seam_steps.begin(), seam_steps.end());
    const double p99 = input_steps[static_cast<size_t>(0.99 * (input_steps.size() - 1))];
    std::printf("tile seams (%zu): largest step near a seam median %.3f max %.3f; input steps median %.3f p99 %.3f\n",
                seam_steps.size(), seam_steps[seam_steps.size() / 2], seam_steps.back(),
                input_steps[input_steps.size() / 2], p99);
    CHECK(seam_steps[seam_steps.size() / 2] <= p99);
}
