#pragma once
// The PCA tab (method pca, paper Sec. 5): the stride model of the current clip's explained
// variance as bars, one slider per component in sigma with the data's own bound drawn on it,
// and a "random coefficients" button. Every change is an undoable set_parameter of
// "pca_coefficients" (a drag is one undo step), so the live preview re-synthesizes.
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "app/model/editor.h"
#include "core/synth/pca.h"

namespace motex::app {

class PcaPanel {
public:
    // Rebuilds the model when the clip, trim, marks or overlap changed.
    void update(const Editor& editor);
    void gui(Editor& editor);
    // The model shown (null when the clip has no strides to build one from).
    const PcaModel* model() const { return m_model ? &*m_model : nullptr; }

private:
    using Key = std::tuple<const Motion*, int, int, std::vector<std::vector<int>>, int>;
    void set_coefficients(Editor& editor, const std::vector<double>& coefficients, int drag_id);

    std::optional<Key> m_key;
    std::optional<PcaModel> m_model;
    std::string m_problem;  // why there is no model, or why an edit was refused
    int m_drag_id = 0;
    unsigned long long m_draws = 0;  // random-coefficient presses, to vary the draw
};

// The largest |c_k| that keeps the coefficients inside the Mahalanobis `bound` with the others
// as they are: sqrt(bound^2 - sum_{j != k} c_j^2), 0 when the others already exceed it.
double component_bound(const std::vector<double>& coefficients, int k, double bound);

// "0.5,-1.25,0" as set_parameter("pca_coefficients") takes it.
std::string coefficients_text(const std::vector<double>& coefficients);

}  // namespace motex::app
