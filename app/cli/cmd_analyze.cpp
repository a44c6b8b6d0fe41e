// `motex-cli analyze`: what the engine sees in a walk: contacts, strides, correlation, metrics.
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/quality.h"
#include "core/analysis/contacts.h"
#include "core/analysis/correlation.h"
#include "core/analysis/feet.h"
#include "core/analysis/metrics_json.h"
#include "core/analysis/strides.h"
#include "core/fk.h"
#include "core/texture.h"

namespace motex::cli {

namespace {

struct AnalyzeOptions {
    ClipsOptions clips;
    bool json = false;
    int top = 5;
};

int contact_frames(const std::vector<bool>& contact) {
    int n = 0;
    for (bool c : contact) n += c ? 1 : 0;
    return n;
}

nlohmann::json contacts_json(const FootContacts& contacts) {
    const auto foot = [](const std::vector<bool>& c) {
        return nlohmann::json{{"contact_frames", contact_frames(c)}, {"touchdowns", touchdowns(c)}};
    };
    return {{"ground_height", contacts.ground_height}, {"left", foot(contacts.left)}, {"right", foot(contacts.right)}};
}

nlohmann::json strides_json(const Motion& motion, const std::vector<int>& boundaries) {
    const std::vector<Stride> strides = strides_from_boundaries(boundaries);
    const StrideStats stats = stride_statistics(motion, strides);
    const CyclePeriod period = detect_cycle_period(motion);
    nlohmann::json json = {
        {"boundaries", boundaries},
        {"count", stats.count},
        {"mean_frames", stats.mean_frames},
        {"std_frames", stats.std_frames},
        {"mean_seconds", stats.mean_seconds},
        {"mean_length_m", stats.mean_length_m},
        {"std_length_m", stats.std_length_m},
        {"autocorrelation_period",
         {{"found", period.found}, {"frames", period.frames}, {"seconds", period.seconds}, {"score", period.score}}},
    };
    if (period.found && stats.count > 0)
        json["period_agreement"] = std::abs(period.frames - stats.mean_frames) / stats.mean_frames;
    return json;
}

nlohmann::json correlation_json(const Motion& motion, int top) {
    const Texture texture = make_texture(motion);
    const Eigen::MatrixXd rho = pearson_correlation(texture.values);
    nlohmann::json pairs = nlohmann::json::array();
    for (const CorrelationPair& p : top_correlations(rho, top))
        pairs.push_back({{"a", texture_column_name(motion.skeleton, texture.columns[size_t(p.a)])},
                         {"b", texture_column_name(motion.skeleton, texture.columns[size_t(p.b)])},
                         {"rho", p.rho}});
    const Eigen::Index n = rho.rows();
    const double mean_abs =
        n > 1 ? (rho.cwiseAbs().sum() - static_cast<double>(n)) / static_cast<double>(n * (n - 1)) : 0.0;
    return {{"channels", n}, {"mean_abs_rho", mean_abs}, {"top_pairs", pairs}};
}

struct Analysis {
    nlohmann::json json;
    MotionMetrics metrics;
};

Result<Analysis> analyze(const std::string& file, const Motion& motion, int top) {
    Result<Feet> feet = find_feet(motion.skeleton);
    if (!feet) return Error{file, 0, 0, feet.error().message};
    const PoseTrack poses = forward_kinematics(motion);
    const FootContacts contacts = detect_contacts(motion, poses, *feet);
    Analysis a;
    a.metrics = compute_metrics(motion);
    a.json = nlohmann::json{
        {"file", file},
        {"frames", motion.frame_count()},
        {"fps", motion.fps},
        {"warnings", motion.warnings},
        {"feet",
         {{"left", motion.skeleton.joints[size_t(feet->left.ankle)].name},
          {"right", motion.skeleton.joints[size_t(feet->right.ankle)].name}}},
        {"contacts", contacts_json(contacts)},
        {"strides", strides_json(motion, stride_boundaries(contacts))},
        {"correlation", correlation_json(motion, top)},
        {"metrics", metrics_json(a.metrics)},
    };
    return a;
}

void print_analysis(const nlohmann::json& a) {
    const nlohmann::json& s = a["strides"];
    const nlohmann::json& p = s["autocorrelation_period"];
    fmt::print("{}\n", a["file"].get<std::string>());
    fmt::print("  frames      {} at {:g} fps\n", a["frames"].get<int>(), a["fps"].get<double>());
    for (const nlohmann::json& w : a["warnings"]) fmt::print("  warning     {}\n", w.get<std::string>());
    fmt::print("  feet        {} / {}\n", a["feet"]["left"].get<std::string>(), a["feet"]["right"].get<std::string>());
    fmt::print("  contacts    left {} frames, right {} frames\n", a["contacts"]["left"]["contact_frames"].get<int>(),
               a["contacts"]["right"]["contact_frames"].get<int>());
    fmt::print("  strides     {} (boundaries {})\n", s["count"].get<int>(), s["boundaries"].dump());
    fmt::print("  stride      {:.1f} +- {:.1f} frames ({:.3f} s), {:.3f} +- {:.3f} m\n", s["mean_frames"].get<double>(),
               s["std_frames"].get<double>(), s["mean_seconds"].get<double>(), s["mean_length_m"].get<double>(),
               s["std_length_m"].get<double>());
    if (p["found"].get<bool>())
        fmt::print("  period      {:.1f} frames by autocorrelation (score {:.2f}){}\n", p["frames"].get<double>(),
                   p["score"].get<double>(),
                   s.contains("period_agreement")
                       ? fmt::format(", {:.1f}% from the touchdowns", 100.0 * s["period_agreement"].get<double>())
                       : std::string());
    else
        fmt::print("  period      not found by autocorrelation\n");
    fmt::print("  correlation {} channels, mean |rho| {:.3f}; top pairs:\n", a["correlation"]["channels"].get<int>(),
               a["correlation"]["mean_abs_rho"].get<double>());
    for (const nlohmann::json& pair : a["correlation"]["top_pairs"])
        fmt::print("    {:+.3f}  {} ~ {}\n", pair["rho"].get<double>(), pair["a"].get<std::string>(),
                   pair["b"].get<std::string>());
}

}  // namespace

Command add_analyze_command(CLI::App& app) {
    auto options = std::make_shared<AnalyzeOptions>();
    CLI::App* command =
        app.add_subcommand("analyze", "Contacts, strides (touchdowns and autocorrelation), correlation, metrics");
    options->clips.add_to(*command);
    command->add_flag("--json", options->json, "Print JSON (an array, one object per file) instead of text");
    command->add_option("--top", options->top, "Most correlated pairs listed (default 5)")->check(CLI::Range(0, 10000));
    return {command, [options]() {
                nlohmann::json all = nlohmann::json::array();
                for (const std::string& file : options->clips.files) {
                    Result<Motion> motion = load_motion(file, options->clips.load_options());
                    if (!motion) return report(motion.error());
                    Result<Analysis> analysis = analyze(file, *motion, options->top);
                    if (!analysis) return report(analysis.error());
                    if (options->json) {
                        all.push_back(std::move(analysis->json));
                    } else {
                        print_analysis(analysis->json);
                        print_quality(analysis->metrics);
                    }
                }
                if (options->json) fmt::print("{}\n", all.dump(2));
                return kExitOk;
            }};
}

}  // namespace motex::cli
