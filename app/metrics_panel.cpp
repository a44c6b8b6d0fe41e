#include "app/metrics_panel.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "app/model/synthesis_job.h"

namespace motex::app {

namespace {

MetricsPair measure(std::shared_ptr<const Motion> input, std::optional<Motion> output,
                    std::shared_ptr<const MethodOutput> method) {
    MetricsPair pair;
    if (input) pair.input = compute_metrics(*input);
    if (output && input) {
        MetricsOptions options;
        options.inputs = {input.get()};
        if (method) {
            if (method->provenance.clip.rows() == output->frame_count()) options.provenance = &method->provenance;
            options.seam_frames = method->seams;
        }
        pair.output = compute_metrics(*output, options);
    }
    return pair;
}

// One row of the table: the name, then the input's and the output's value ("-" when absent).
template <class Format>
void row(const char* name, const MetricsPair& pair, Format format) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    for (const std::optional<MotionMetrics>* m : {&pair.input, &pair.output}) {
        ImGui::TableNextColumn();
        const std::string text = m->has_value() ? format(**m) : std::string("-");
        ImGui::TextUnformatted(text.c_str());
    }
}

std::string fixed(double v, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

std::string worst_seam(const MotionMetrics& m) {
    if (m.seams.empty()) return "-";
    const auto worst = std::max_element(m.seams.begin(), m.seams.end(),
                                        [](const SeamJerk& a, const SeamJerk& b) { return a.ratio < b.ratio; });
    return std::to_string(m.seams.size()) + ", worst " + fixed(worst->ratio, 2) + "x p99 (frame " +
           std::to_string(worst->frame) + ")";
}

}  // namespace

void MetricsPanel::set_preview(const Document* preview, std::shared_ptr<const MethodOutput> output,
                               unsigned long long generation) {
    m_preview = preview;
    m_output = std::move(output);
    m_generation = generation;
}

void MetricsPanel::update(const Editor& editor, bool wait) {
    if (m_pending.valid()) {
        if (wait) m_pending.wait();
        if (m_pending.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
        m_shown = m_pending.get();
    }
    const ClipState* clip = editor.state().current_clip();
    const std::shared_ptr<const Motion> motion = editor.current_motion();
    const Key wanted{motion.get(), clip ? clip->trim_first : 0,
                     clip && motion ? clip->trim_end(motion->frame_count()) : 0, m_preview ? m_generation : 0};
    if (m_computed == wanted) return;
    m_computed = wanted;
    std::shared_ptr<const Motion> input;
    if (Result<SynthesisRequest> request = editor.synthesis_request(); request && !request->clips.empty())
        input = request->clips.front();
    std::optional<Motion> output;
    if (m_preview) output = m_preview->motion;
    m_pending = std::async(std::launch::async, measure, std::move(input), std::move(output), m_output);
    if (wait) update(editor, true);  // takes the result just started; the key now matches
}

void MetricsPanel::gui() {
    if (busy()) ImGui::TextDisabled("measuring...");
    if (!m_shown.input) {
        ImGui::TextDisabled("No motion loaded.");
        return;
    }
    if (!ImGui::BeginTable("##metrics", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
    ImGui::TableSetupColumn("metric");
    ImGui::TableSetupColumn("input clip");
    ImGui::TableSetupColumn("synthesized");
    ImGui::TableHeadersRow();
    const MetricsPair& p = m_shown;
    row("frames", p,
        [](const MotionMetrics& m) { return std::to_string(m.frames) + " (" + fixed(m.duration_s, 2) + " s)"; });
    row("foot-skate ratio (GMD)", p, [](const MotionMetrics& m) { return m.skate ? fixed(m.skate->ratio, 3) : "-"; });
    row("swing-foot drag", p,
        [](const MotionMetrics& m) { return m.skate ? fixed(m.skate->swing_drag_ratio, 3) : "-"; });
    row("foot-skate refined", p,
        [](const MotionMetrics& m) { return m.skate ? fixed(m.skate->refined_ratio, 3) : "-"; });
    row("sliding (mm/frame)", p, [](const MotionMetrics& m) { return m.skate ? fixed(m.skate->sliding_mm, 2) : "-"; });
    row("jerk mean (m/s^3)", p, [](const MotionMetrics& m) { return fixed(m.jerk.mean_m_s3, 0); });
    row("jerk p99 (m/s^3)", p, [](const MotionMetrics& m) { return fixed(m.jerk.p99_m_s3, 0); });
    row("seams", p, worst_seam);
    row("coverage", p, [](const MotionMetrics& m) { return m.coverage ? fixed(m.coverage->ratio, 2) : "-"; });
    // GANimator's suite: the synthesized walk against the input clip (6D rotations + contacts at 30 fps).
    row("coverage (GANimator)", p, [](const MotionMetrics& m) {
        return m.single_example ? fixed(100.0 * m.single_example->coverage, 1) + "%" : "-";
    });
    row("global diversity", p,
        [](const MotionMetrics& m) { return m.single_example ? fixed(m.single_example->global_diversity, 3) : "-"; });
    row("local diversity", p,
        [](const MotionMetrics& m) { return m.single_example ? fixed(m.single_example->local_diversity, 3) : "-"; });
    row("longest verbatim run", p, [](const MotionMetrics& m) {
        return m.novelty ? fixed(m.novelty->longest_run_s, 2) + " s (" + std::to_string(m.novelty->longest_run_frames) +
                               " frames)"
                         : "-";
    });
    row("strides (touchdowns)", p, [](const MotionMetrics& m) { return std::to_string(m.strides.touchdown.count); });
    row("stride period", p, [](const MotionMetrics& m) {
        return m.strides.touchdown.count > 0 ? fixed(m.strides.touchdown.mean_frames, 1) + " frames, " +
                                                   fixed(m.strides.touchdown.mean_seconds, 2) + " s"
                                             : "-";
    });
    row("period (autocorrelation)", p, [](const MotionMetrics& m) {
        return m.strides.autocorrelation.found ? fixed(m.strides.autocorrelation.seconds, 2) + " s" : "not found";
    });
    ImGui::EndTable();
    for (const std::optional<MotionMetrics>* m : {&p.input, &p.output})
        if (m->has_value())
            for (const std::string& note : (*m)->notes) ImGui::TextDisabled("%s", note.c_str());
}

}  // namespace motex::app
