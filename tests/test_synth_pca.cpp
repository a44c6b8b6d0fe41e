// pca, PCA strides (core/synth/pca.h), on CMU 07_05, the Bandai walk and the subject-07 walks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/analysis/strides.h"
#include "core/io/motion_file.h"
#include "core/synth/join.h"
#include "core/synth/pca.h"
#include "core/synth/seam.h"
#include "core/synth/settings.h"
#include "support.h"

using namespace motex;

namespace {

struct Walk {
    std::vector<Motion> clips;
    std::vector<Texture> inputs;
    std::vector<std::vector<Stride>> strides;
    const Skeleton& skeleton() const { return clips.front().skeleton; }
};

Walk load_walk(const std::vector<std::string>& paths, const std::string& asf = {}) {
    Walk w;
    for (const std::string& p : paths) {
        LoadOptions options;
        if (!asf.empty()) options.asf = test::mocap(asf);
        Result<Motion> m = load_motion(test::mocap(p), options);
        REQUIRE(m.ok());
        w.clips.push_back(std::move(*m));
        w.inputs.push_back(make_texture(w.clips.back()));
    }
    Result<std::vector<std::vector<Stride>>> s = clip_strides(w.clips, {});
    REQUIRE(s.ok());
    w.strides = std::move(*s);
    return w;
}

// The BVH's frame 0 is a T-pose; the jump out of it reads as a right touchdown at frame 3,
// so the first detected "stride" (3..135) is a partial one whose lead-in is the T-pose: left out.
const Walk& walk_0705() {
    static const Walk w = [] {
        Walk walk = load_walk({"cmu-bvh/motion-viewer/07_05.bvh"});
        std::vector<Stride>& s = walk.strides.front();
        s.erase(std::remove_if(s.begin(), s.end(), [](const Stride& st) { return st.first < 10; }), s.end());
        return walk;
    }();
    return w;
}

const Walk& walk_bandai() {
    static const Walk w = load_walk({"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"});
    return w;
}

const Walk& walk_07_all() {
    static const Walk w = [] {
        std::vector<std::string> paths;
        for (const char* name : {"07_01", "07_02", "07_04", "07_05", "07_06", "07_07", "07_08", "07_09", "07_10"})
            paths.push_back(std::string("cmu-amc/mocapPlayer/") + name + "-walk.amc");
        return load_walk(paths, "cmu-amc/mocapPlayer/07-walk.asf");
    }();
    return w;
}

int stride_total(const Walk& w) {
    int n = 0;
    for (const auto& s : w.strides) n += static_cast<int>(s.size());
    return n;
}

// The method alone, as the facade calls it.
Result<MethodOutput> run_pca(const Skeleton& skeleton, const std::vector<Texture>& textures,
                             const std::vector<std::vector<Stride>>& strides, const PcaSynthesisParams& params) {
    RunControl control;
    return synthesize_pca(MethodInput{skeleton, textures, strides}, params, control);
}

PcaSynthesisParams pca_settings(std::uint64_t seed, int frames = 1200) {
    PcaSynthesisParams s;
    s.frames = frames;
    s.seed = seed;
    return s;
}

// The stride resampled independently of the model: linear interpolation at
// first + i * duration / L for i in [-lead, L), from the first sample inside the clip on
// (`from`: the model makes up lead-in the clip does not have).
TextureMatrix resampled_stride(const Texture& t, const Stride& s, const PcaModel& m, int& from) {
    TextureMatrix out(m.samples(), t.column_count());
    from = 0;
    for (int i = -m.lead; i < m.length; ++i) {
        const double at = s.first + i * static_cast<double>(s.length()) / m.length;
        if (at < 0.0) {
            out.row(i + m.lead).setZero();
            from = i + m.lead + 1;
            continue;
        }
        const int i0 = static_cast<int>(std::floor(at));
        const double f = at - i0;
        const int i1 = std::min(i0 + 1, t.frame_count() - 1);
        out.row(i + m.lead) = (1.0 - f) * t.values.row(i0) + f * t.values.row(i1);
    }
    return out;
}

// Reconstruction of every real stride from all its components is the resampled stride.
void check_reconstruction(const Walk& w, const PcaModel& m) {
    REQUIRE(m.stride_count() == stride_total(w));
    REQUIRE(m.component_count() == m.stride_count() - 1);
    for (int i = 0; i < m.stride_count(); ++i) {
        const Texture& t = w.inputs[static_cast<size_t>(m.stride_clip[static_cast<size_t>(i)])];
        int from = 0;
        const TextureMatrix full = resampled_stride(t, m.sources[static_cast<size_t>(i)], m, from);
        const TextureMatrix expected = full.bottomRows(m.samples() - from);
        std::vector<double> c(static_cast<size_t>(m.component_count()));
        for (int k = 0; k < m.component_count(); ++k) c[static_cast<size_t>(k)] = m.coefficients(i, k);
        const TextureMatrix got = reconstruct_stride(m, c, m.length, m.lead).bottomRows(m.samples() - from);
        REQUIRE(got.rows() == expected.rows());
        // Whole turns may have been added to a stride's angle columns (align_turns): compare modulo 360.
        TextureMatrix diff = got - expected;
        for (Eigen::Index c2 = 0; c2 < diff.cols(); ++c2)
            if (t.columns[static_cast<size_t>(c2)].is_angle)
                diff.col(c2) = diff.col(c2).unaryExpr([](double d) { return d - 360.0 * std::round(d / 360.0); });
        const double scale = expected.cwiseAbs().maxCoeff();
        CHECK(diff.cwiseAbs().maxCoeff() <= 1e-9 * scale);
        // The mean alone is not the stride: the check above could fail.
        const TextureMatrix mean_only = reconstruct_stride(m, {}, m.length, m.lead).bottomRows(m.samples() - from);
        CHECK((mean_only - expected).cwiseAbs().maxCoeff() > 1e-3 * scale);
    }
}

void check_explained(const PcaModel& m, const char* name) {
    REQUIRE(m.component_count() >= 1);
    CHECK(m.explained.sum() == Approx(1.0).epsilon(1e-9));
    for (Eigen::Index k = 1; k < m.explained.size(); ++k) CHECK(m.explained[k] <= m.explained[k - 1]);
    CHECK((m.sigma.array() > 0.0).all());
    std::printf("pca %s: %d strides, L %d, lead %d, %d components, explained", name, m.stride_count(), m.length, m.lead,
                m.component_count());
    for (Eigen::Index k = 0; k < std::min<Eigen::Index>(m.explained.size(), 6); ++k)
        std::printf(" %.3f", m.explained[k]);
    std::printf(", bound %.3f; strides", m.mahalanobis_bound);
    for (int i = 0; i < m.stride_count(); ++i)
        std::printf(" %d:%d..%d", m.stride_clip[static_cast<size_t>(i)], m.sources[static_cast<size_t>(i)].first,
                    m.sources[static_cast<size_t>(i)].last);
    std::printf("\n");
}

std::vector<int> durations_from_notes(const MethodOutput& out) {
    std::vector<int> d;
    for (const std::string& note : out.notes)
        if (note.rfind("durations ", 0) == 0) {
            std::stringstream ss(note.substr(10));
            int v = 0;
            while (ss >> v) d.push_back(v);
        }
    return d;
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

struct SeamReport {
    int checked = 0, over = 0;
    double worst_ratio = 0.0;
};

// Per joint group: the largest weighted frame-to-frame step in a window of 2 * reach rows
// around each seam frame, against the 99th percentile of the same statistic over every
// window of the inputs (rows 2.. : row 0 repeats row 1, and a BVH's frame 0 may be a T-pose).
SeamReport seam_steps(const Walk& w, const MethodOutput& out, int reach) {
    const Eigen::RowVectorXd weights = texture_column_weights(w.inputs);
    const std::vector<std::vector<int>> groups = joint_column_groups(w.skeleton(), w.inputs.front().columns);
    auto steps_of = [&](const TextureMatrix& v, const std::vector<int>& g) {
        Eigen::VectorXd steps = Eigen::VectorXd::Zero(v.rows());
        for (Eigen::Index r = 1; r < v.rows(); ++r)
            for (int c : g) steps[r] += std::pow((v(r, c) - v(r - 1, c)) * weights[c], 2);
        return steps.cwiseSqrt().eval();
    };
    const int window = 2 * reach;
    SeamReport report;
    for (const std::vector<int>& g : groups) {
        if (g.empty()) continue;
        std::vector<double> input_windows;
        for (const Texture& t : w.inputs) {
            const Eigen::VectorXd steps = steps_of(t.values, g);
            for (Eigen::Index r = 2; r + window <= steps.size(); ++r)
                input_windows.push_back(steps.segment(r, window).maxCoeff());
        }
        const double p99 = percentile(input_windows, 0.99);
        const Eigen::VectorXd steps = steps_of(out.values, g);
        for (int f : out.seams) {
            const Eigen::Index first = std::clamp<Eigen::Index>(f - reach, 1, steps.size() - window);
            const double worst = steps.segment(first, window).maxCoeff();
            ++report.checked;
            report.over += worst > p99;
            if (p99 > 0.0) report.worst_ratio = std::max(report.worst_ratio, worst / p99);
        }
    }
    return report;
}

int forward_column(const Texture& t) {
    for (size_t c = 0; c < t.columns.size(); ++c)
        if (t.columns[c].root_delta == kForwardSpeed) return static_cast<int>(c);
    return -1;
}

// Synthesis checks shared by the real walks.
void check_synthesis(const Walk& w, const char* name) {
    const PcaSynthesisParams s = pca_settings(7);
    const auto start = std::chrono::steady_clock::now();
    Result<MethodOutput> r = run_pca(w.skeleton(), w.inputs, w.strides, s);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(r.ok());
    CHECK(r->values.rows() == 1200);
    CHECK(r->values.cols() == w.inputs.front().column_count());
    CHECK(r->values.allFinite());
    CHECK((r->provenance.clip.array() == -1).all());
    CHECK((r->provenance.frame.array() == -1).all());

    // Deterministic; another seed gives another walk.
    Result<MethodOutput> again = run_pca(w.skeleton(), w.inputs, w.strides, s);
    REQUIRE(again.ok());
    CHECK(again->values == r->values);
    Result<MethodOutput> other = run_pca(w.skeleton(), w.inputs, w.strides, pca_settings(8));
    REQUIRE(other.ok());
    CHECK((other->values - r->values).cwiseAbs().maxCoeff() > 1.0);

    // Strides re-timed to real durations; together they cover the output exactly.
    Result<PcaModel> m = build_pca_model(w.inputs, w.strides, PcaParams{s.overlap, 0});
    REQUIRE(m.ok());
    const std::vector<int> durations = durations_from_notes(*r);
    REQUIRE(!durations.empty());
    long long covered = 0;
    for (int d : durations) {
        CHECK(std::find(m->durations.begin(), m->durations.end(), d) != m->durations.end());
        covered += d;
    }
    CHECK(covered >= 1200);
    CHECK(covered - durations.back() < 1200);
    CHECK(r->seams.size() == durations.size() - 1);
    if (m->stride_count() > 2) CHECK(std::set<int>(durations.begin(), durations.end()).size() > 1);

    // Seams continuous against the inputs' own frame-to-frame steps.
    const SeamReport seams = seam_steps(w, *r, s.overlap);
    std::printf(
        "pca %s: 1200 frames in %.1f ms, %zu strides, seam steps over the input p99: %d of %d "
        "(joint, seam) pairs, worst %.2f x p99\n",
        name, ms, durations.size(), seams.over, seams.checked, seams.worst_ratio);
    CHECK(seams.over <= seams.checked / 10);  // at most 10 %: the input's own windows have 1 % above
    CHECK(seams.worst_ratio < 2.0);

    // Rotation channels never jump a whole turn or more than twice the inputs' largest step.
    Eigen::RowVectorXd limit = Eigen::RowVectorXd::Zero(w.inputs.front().column_count());
    for (const Texture& t : w.inputs)
        limit = limit.cwiseMax(2.0 *
                               (t.values.bottomRows(t.frame_count() - 2) - t.values.middleRows(1, t.frame_count() - 2))
                                   .cwiseAbs()
                                   .colwise()
                                   .maxCoeff());
    const TextureMatrix steps = (r->values.bottomRows(1199) - r->values.topRows(1199)).cwiseAbs();
    int over = 0;
    for (Eigen::Index c = 0; c < steps.cols(); ++c)
        if (w.inputs.front().columns[static_cast<size_t>(c)].is_angle)
            over += (steps.col(c).array() > limit[c] + 1e-9).count();
    CHECK(over == 0);

    // It keeps walking at the input's pace.
    const int fwd = forward_column(w.inputs.front());
    REQUIRE(fwd >= 0);
    double input_sum = 0.0;
    int input_frames = 0;
    for (size_t k = 0; k < w.strides.size(); ++k)
        for (const Stride& st : w.strides[k]) {
            input_sum += w.inputs[k].values.col(fwd).segment(st.first, st.length()).sum();
            input_frames += st.length();
        }
    const double input_speed = input_sum / input_frames, output_speed = r->values.col(fwd).mean();
    for (const std::string& note : r->notes) std::printf("pca %s note: %s\n", name, note.c_str());
    std::printf("pca %s: forward speed input %.3f output %.3f\n", name, input_speed, output_speed);
    CHECK(std::abs(output_speed - input_speed) <= 0.15 * std::abs(input_speed));
}

}  // namespace

TEST_CASE("pca rejects bad input", "[synth][pca]") {
    const Walk& w = walk_0705();
    auto model_fails = [&](const std::vector<Texture>& inputs, const std::vector<std::vector<Stride>>& st,
                           const std::string& text) {
        Result<PcaModel> r = build_pca_model(inputs, st);
        REQUIRE_FALSE(r.ok());
        CHECK_THAT(r.error().message, Catch::Contains(text));
    };
    model_fails(w.inputs, {{}}, "expected at least one whole stride");
    model_fails(w.inputs, {}, "expected strides for 1 clips");
    model_fails({}, {}, "expected at least one input clip");
    model_fails(w.inputs, {{Stride{500, 600}}}, "expected strides inside clip 1");
    model_fails(w.inputs, {{Stride{-3, 20}}}, "expected strides inside clip 1");
    Texture narrow = w.inputs.front();
    narrow.values.conservativeResize(Eigen::NoChange, narrow.values.cols() - 1);
    narrow.columns.pop_back();
    model_fails({w.inputs.front(), narrow}, {w.strides.front(), w.strides.front()}, "expected input 2 to have");
    Texture broken = w.inputs.front();
    broken.values(200, 3) = std::nan("");
    model_fails({broken}, w.strides, "expected finite values");
    Result<PcaModel> negative = build_pca_model(w.inputs, w.strides, PcaParams{-1, 0});
    CHECK_FALSE(negative.ok());
    Result<PcaModel> huge = build_pca_model(w.inputs, w.strides, PcaParams{1 << 30, 0});
    REQUIRE_FALSE(huge.ok());
    CHECK_THAT(huge.error().message, Catch::Contains("expected fewer or shorter strides"));

    auto synth_fails = [&](const std::vector<std::vector<Stride>>& st, const PcaSynthesisParams& s,
                           const std::string& text) {
        Result<MethodOutput> r = run_pca(w.skeleton(), w.inputs, st, s);
        REQUIRE_FALSE(r.ok());
        CHECK_THAT(r.error().message, Catch::Contains(text));
    };
    synth_fails({{}}, pca_settings(1), "expected at least one whole stride");
    PcaSynthesisParams s = pca_settings(1, 0);
    synth_fails(w.strides, s, "expected frames");
    s = pca_settings(1, -5);
    synth_fails(w.strides, s, "expected frames");
    s = pca_settings(1, kMaxSynthesisFrames + 1);
    synth_fails(w.strides, s, "expected frames");
    s = pca_settings(1);
    s.overlap = -1;
    synth_fails(w.strides, s, "expected overlap");
    s = pca_settings(1);
    s.blend = -2;
    synth_fails(w.strides, s, "expected blend");
    s = pca_settings(1);
    s.coefficients = std::vector<double>(static_cast<size_t>(stride_total(w)), 0.5);  // K = S - 1
    synth_fails(w.strides, s, "expected at most");
    s.coefficients = {std::nan("")};
    synth_fails(w.strides, s, "expected finite PCA coefficients");
}

TEST_CASE("pca model of 07_05 reconstructs its strides", "[synth][pca][real]") {
    const Walk& w = walk_0705();
    REQUIRE(stride_total(w) >= 2);
    Result<PcaModel> m = build_pca_model(w.inputs, w.strides, PcaParams{20, 0});
    REQUIRE(m.ok());
    double mean_length = 0.0;
    for (const Stride& st : w.strides.front()) mean_length += st.length();
    CHECK(m->length == std::lround(mean_length / static_cast<double>(w.strides.front().size())));
    CHECK(m->lead == static_cast<int>(
                         std::ceil(20.0 * m->length / std::min_element(m->durations.begin(), m->durations.end())[0])));
    check_explained(*m, "07_05");
    check_reconstruction(w, *m);

    // Given coefficients: every stride is the same, the mean for all zeros.
    PcaSynthesisParams s = pca_settings(3, 600);
    s.coefficients = {0.0};
    Result<MethodOutput> r = run_pca(w.skeleton(), w.inputs, w.strides, s);
    REQUIRE(r.ok());
    const std::vector<int> durations = durations_from_notes(*r);
    REQUIRE(durations.size() >= 2);
    const TextureMatrix mean = reconstruct_stride(*m, {}, durations[1]);
    // Stride 2 away from its join region equals the re-timed mean stride.
    const int at = durations[0] + s.overlap + s.blend;
    const int rows = std::min(durations[1] - 2 * (s.overlap + s.blend), 600 - at);
    REQUIRE(rows > 10);
    CHECK((r->values.middleRows(at, rows) - mean.middleRows(s.overlap + s.blend, rows)).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("pca on the Bandai walk: model, bound, synthesis", "[synth][pca][real]") {
    const Walk& w = walk_bandai();
    REQUIRE(stride_total(w) >= 6);
    const auto start = std::chrono::steady_clock::now();
    Result<PcaModel> m = build_pca_model(w.inputs, w.strides, PcaParams{20, 0});
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(m.ok());
    std::printf("pca Bandai: model built in %.2f ms\n", ms);
    check_explained(*m, "Bandai");
    check_reconstruction(w, *m);
    // With every component the real strides all lie at (S - 1) / sqrt(S) sigma from the mean.
    const double s = m->stride_count();
    CHECK(m->mahalanobis_bound == Approx((s - 1.0) / std::sqrt(s)).epsilon(1e-6));

    Random random(11);
    double farthest = 0.0, sum_sq = 0.0;
    const int draws = 4000;
    for (int i = 0; i < draws; ++i) {
        const std::vector<double> c = random_coefficients(*m, random);
        REQUIRE(c.size() == static_cast<size_t>(m->component_count()));
        farthest = std::max(farthest, mahalanobis_distance(c));
        sum_sq += c[0] * c[0];
    }
    CHECK(farthest <= m->mahalanobis_bound);
    CHECK(farthest > 0.8 * m->mahalanobis_bound);  // the draws use the room they have
    CHECK(sum_sq / draws > 0.2);                   // not collapsed onto the mean

    // Fewer components: the bound is over the kept ones.
    Result<PcaModel> two = build_pca_model(w.inputs, w.strides, PcaParams{20, 2});
    REQUIRE(two.ok());
    CHECK(two->component_count() == 2);
    CHECK(two->mahalanobis_bound < m->mahalanobis_bound);
    CHECK(two->explained[0] == Approx(m->explained[0]));

    check_synthesis(w, "Bandai");
}

TEST_CASE("pca on 07_05: synthesis", "[synth][pca][real]") { check_synthesis(walk_0705(), "07_05"); }

TEST_CASE("pca over all subject-07 walks", "[synth][pca][real]") {
    const Walk& w = walk_07_all();
    REQUIRE(stride_total(w) >= 8);
    const auto start = std::chrono::steady_clock::now();
    Result<PcaModel> m = build_pca_model(w.inputs, w.strides, PcaParams{20, 0});
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(m.ok());
    std::printf("pca subject 07: model built in %.2f ms\n", ms);
    check_explained(*m, "subject 07");
    check_reconstruction(w, *m);
    check_synthesis(w, "subject 07");
}
