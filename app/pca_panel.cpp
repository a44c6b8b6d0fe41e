#include "app/pca_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/analysis/strides.h"
#include "core/random.h"

namespace motex::app {

namespace {

constexpr float kPracticalSigma = 4.0f;  // the sliders' range, +-: the data's bound is near 2 to 3

// The practical range, inside the table's (core/synth/settings.h), so a slider never offers a
// coefficient that set_parameter refuses.
float slider_sigma() {
    const Parameter& coefficients = *find_parameter("pca_coefficients");
    return std::min({kPracticalSigma, float(coefficients.max), float(-coefficients.min)});
}

}  // namespace

double component_bound(const std::vector<double>& coefficients, int k, double bound) {
    double others = 0.0;
    for (int j = 0; j < int(coefficients.size()); ++j)
        if (j != k) others += coefficients[size_t(j)] * coefficients[size_t(j)];
    return std::sqrt(std::max(0.0, bound * bound - others));
}

std::string coefficients_text(const std::vector<double>& coefficients) {
    std::string text;
    for (const double c : coefficients) {
        char number[32];
        std::snprintf(number, sizeof number, "%.3f", c);
        text += (text.empty() ? "" : ",") + std::string(number);
    }
    return text.empty() ? "none" : text;
}

void PcaPanel::update(const Editor& editor) {
    const ClipState* clip = editor.state().current_clip();
    const std::shared_ptr<const Motion> motion = editor.current_motion();
    if (!clip || !motion) {
        m_key.reset();
        m_model.reset();
        m_problem = "No motion loaded.";
        return;
    }
    Key key{
        motion.get(), clip->trim_first, clip->trim_end(motion->frame_count()), {}, editor.state().synthesis.overlap};
    std::vector<int> marks;
    for (const int mark : clip->marks)
        if (mark >= std::get<1>(key) && mark <= std::get<2>(key)) marks.push_back(mark);
    std::get<3>(key) = {marks};
    if (m_key == key) return;
    m_key = key;
    m_model.reset();
    m_problem.clear();
    Result<SynthesisRequest> request = editor.synthesis_request();
    if (!request) {
        m_problem = request.error().message;
        return;
    }
    std::vector<Motion> clips;
    std::vector<Texture> textures;
    for (const std::shared_ptr<const Motion>& c : request->clips) {
        clips.push_back(*c);
        textures.push_back(make_texture(*c));
    }
    Result<std::vector<std::vector<Stride>>> strides = clip_strides(clips, request->settings.boundaries);
    if (!strides) {
        m_problem = strides.error().message;
        return;
    }
    PcaParams params;
    params.margin_frames = request->settings.overlap;
    Result<PcaModel> model = build_pca_model(textures, *strides, params);
    if (!model) {
        m_problem = model.error().message;
        return;
    }
    m_model = std::move(*model);
}

void PcaPanel::set_coefficients(Editor& editor, const std::vector<double>& coefficients, int drag_id) {
    if (Status done = editor.set_parameter("pca_coefficients", coefficients_text(coefficients), drag_id); !done)
        m_problem = done.error().message;
}

void PcaPanel::gui(Editor& editor) {
    const SynthesisSettings& settings = editor.state().synthesis;
    if (settings.method != Method::Pca) {
        ImGui::TextDisabled("The method is %s; these sliders drive the pca method.", method_name(settings.method));
        ImGui::SameLine();
        if (ImGui::SmallButton("use pca"))
            if (Status done = editor.set_parameter("method", "pca"); !done) m_problem = done.error().message;
    }
    if (!m_model) {
        ImGui::TextWrapped("No stride model: %s", m_problem.c_str());
        return;
    }
    const PcaModel& model = *m_model;
    const int k_count = model.component_count();
    ImGui::Text("%d strides of %d frames, %d components; bound %.2f sigma", model.stride_count(), model.length, k_count,
                model.mahalanobis_bound);
    if (k_count == 0) return;
    std::vector<float> bars(static_cast<size_t>(k_count));
    for (int k = 0; k < k_count; ++k) bars[size_t(k)] = float(model.explained(k));
    ImGui::PlotHistogram("##explained", bars.data(), k_count, 0, "explained variance", 0.0f, 1.0f,
                         ImVec2(ImGui::GetContentRegionAvail().x, 70.0f));

    std::vector<double> coefficients = settings.pca_coefficients;
    const bool random_per_stride = coefficients.empty();
    coefficients.resize(size_t(k_count), 0.0);
    if (ImGui::Button("random coefficients")) {
        Random random(settings.seed * 1000003ull + ++m_draws);
        set_coefficients(editor, random_coefficients(model, random), 0);
    }
    ImGui::SameLine();
    if (ImGui::Button("random per stride")) set_coefficients(editor, {}, 0);
    ImGui::SameLine();
    ImGui::TextDisabled(random_per_stride ? "(now: each stride drawn at random)" : "(now: every stride these)");
    if (!m_problem.empty()) ImGui::TextWrapped("%s", m_problem.c_str());

    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float sigma = slider_sigma();
    for (int k = 0; k < k_count; ++k) {
        ImGui::PushID(k);
        float value = float(coefficients[size_t(k)]);
        char label[48];
        std::snprintf(label, sizeof label, "c%d (%.0f%%)", k + 1, 100.0 * model.explained(k));
        const bool changed =
            ImGui::SliderFloat(label, &value, -sigma, sigma, "%.2f sigma", ImGuiSliderFlags_AlwaysClamp);
        if (ImGui::IsItemActivated()) m_drag_id = editor.new_drag_id();
        // The bound: how far this component may go with the others as they are.
        const ImVec2 lo = ImGui::GetItemRectMin();
        const float slider_width = ImGui::CalcItemWidth();
        const float bound = float(std::min<double>(sigma, component_bound(coefficients, k, model.mahalanobis_bound)));
        for (const float edge : {-bound, bound}) {
            const float x = lo.x + (edge + sigma) / (2.0f * sigma) * slider_width;
            draw->AddLine(ImVec2(x, lo.y), ImVec2(x, ImGui::GetItemRectMax().y), IM_COL32(255, 200, 60, 255), 2.0f);
        }
        if (changed && double(value) != coefficients[size_t(k)]) {
            coefficients[size_t(k)] = double(value);
            set_coefficients(editor, coefficients, m_drag_id);
        }
        ImGui::PopID();
    }
    ImGui::TextDisabled("orange marks: the data's Mahalanobis bound for each slider, the others held");
}

}  // namespace motex::app
