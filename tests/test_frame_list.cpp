#include <catch2/catch.hpp>

#include "core/io/frame_list.h"

using namespace motex;

TEST_CASE("frame lists accept numbers, ranges and steps", "[cli]") {
    auto frames = parse_frame_list("0,10,20", 100);
    REQUIRE(frames.ok());
    CHECK(*frames == std::vector<int>{0, 10, 20});
    frames = parse_frame_list("5-8,2", 100);
    REQUIRE(frames.ok());
    CHECK(*frames == std::vector<int>{5, 6, 7, 8, 2});
    frames = parse_frame_list("0-99:25", 100);
    REQUIRE(frames.ok());
    CHECK(*frames == std::vector<int>{0, 25, 50, 75});
}

TEST_CASE("frame lists reject what is not a frame of the clip", "[cli]") {
    auto bad = parse_frame_list("0,abc", 100);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().column == 3);
    CHECK(bad.error().to_string() == "--frames:1:3: error: expected a frame number in 'abc'");
    CHECK_FALSE(parse_frame_list("100", 100).ok());
    CHECK(parse_frame_list("100", 100).error().message.find("below 100") != std::string::npos);
    CHECK_FALSE(parse_frame_list("-1", 100).ok());
    CHECK_FALSE(parse_frame_list("", 100).ok());
    CHECK_FALSE(parse_frame_list("1,,2", 100).ok());
    CHECK_FALSE(parse_frame_list("9-3", 100).ok());
    CHECK_FALSE(parse_frame_list("0-9:0", 100).ok());
    CHECK_FALSE(parse_frame_list("99999999999999999999", 100).ok());
    CHECK_FALSE(parse_frame_list("0-2000000:1", 3000000).ok());
}
