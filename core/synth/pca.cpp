#include "core/synth/pca.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/eigen_dense.h"
#include "core/synth/join.h"
#include "core/synth/settings.h"

namespace motex {

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Bound on what a model may allocate (strides x samples x columns values): user-given strides
// could overlap or repeat without limit.
constexpr double kMaxModelValues = 32.0 * 1024 * 1024;
// Components whose variance is below this share of the largest carry rounding, not data.
constexpr double kNegligibleVariance = 1e-13;
// Redraws of random coefficients before falling back to scaling the last draw into the bound.
constexpr int kMaxCoefficientDraws = 256;

Status check_inputs(const std::vector<Texture>& inputs) {
    if (inputs.empty()) return engine_error("expected at least one input clip");
    const Texture& first = inputs.front();
    if (first.column_count() == 0 || first.columns.size() != static_cast<size_t>(first.column_count()))
        return engine_error("expected input 1 to have one column descriptor per texture column");
    for (size_t i = 0; i < inputs.size(); ++i) {
        const Texture& t = inputs[i];
        const std::string which = "input " + std::to_string(i + 1);
        if (t.column_count() != first.column_count() || t.columns.size() != first.columns.size())
            return engine_error("expected " + which + " to have " + std::to_string(first.column_count()) +
                                " texture columns, got " + std::to_string(t.column_count()));
        for (size_t c = 0; c < t.columns.size(); ++c)
            if (t.columns[c].joint != first.columns[c].joint ||
                t.columns[c].root_delta != first.columns[c].root_delta ||
                t.columns[c].is_angle != first.columns[c].is_angle)
                return engine_error("expected " + which + " to have the same texture columns as input 1");
        if (!t.values.allFinite()) return engine_error("expected finite values in " + which);
    }
    return Ok{};
}

// out = `values` linearly interpolated at fractional row `t` (clamped to its rows).
template <class Source, class Row>
void interpolate_row(const Source& values, double t, Eigen::Index rows, Row&& out) {
    t = std::clamp(t, 0.0, static_cast<double>(rows - 1));
    const Eigen::Index i0 = std::min(static_cast<Eigen::Index>(std::floor(t)), rows - 1);
    const Eigen::Index i1 = std::min(i0 + 1, rows - 1);
    const double f = t - static_cast<double>(i0);
    out = (1.0 - f) * values.row(i0) + f * values.row(i1);
}

// The stride's samples (lead + length) x columns, written flattened sample-major into `flat`.
void resample_stride(const Texture& input, const Stride& s, int length, int lead, Eigen::Ref<Eigen::VectorXd> flat) {
    const Eigen::Index columns = input.values.cols(), rows = input.values.rows();
    Eigen::Map<RowMajorMatrix> block(flat.data(), lead + length, columns);
    const double step = static_cast<double>(s.length()) / length;
    const double period = s.length();
    // Lead-in the clip does not have: one period later, shifted so it meets frame `first`.
    Eigen::RowVectorXd at_end(columns), shift(columns);
    interpolate_row(input.values, s.first + period, rows, at_end);
    shift = input.values.row(s.first) - at_end;
    Eigen::RowVectorXd row(columns);
    for (int i = -lead; i < length; ++i) {
        const double t = s.first + i * step;
        if (t >= 0.0) {
            interpolate_row(input.values, t, rows, row);
        } else {
            interpolate_row(input.values, t + period, rows, row);
            row += shift;
        }
        block.row(i + lead) = row;
    }
}

// Shifts each stride's angle columns by whole turns to lie nearest stride 0's.
void align_turns(const std::vector<TextureColumn>& columns, int samples, Eigen::MatrixXd& strides) {
    const Eigen::Index column_count = static_cast<Eigen::Index>(columns.size());
    for (Eigen::Index c = 0; c < column_count; ++c) {
        if (!columns[static_cast<size_t>(c)].is_angle) continue;
        auto column_of = [&](Eigen::Index s) {
            return Eigen::Map<Eigen::VectorXd, 0, Eigen::InnerStride<>>(strides.col(s).data() + c, samples,
                                                                        Eigen::InnerStride<>(column_count));
        };
        const double reference = column_of(0).mean();
        for (Eigen::Index s = 1; s < strides.cols(); ++s) {
            auto column = column_of(s);
            const double turns = std::round((reference - column.mean()) / 360.0);
            if (turns != 0.0) column.array() += 360.0 * turns;
        }
    }
}

// Fills mean, components, sigma, explained, coefficients and the bound from model.strides.
void principal_components(PcaModel& model, int max_components) {
    const Eigen::Index strides = model.strides.cols();
    model.mean = model.strides.rowwise().mean();
    // Weighted, centred data: one weight per flattened entry (the column's, every sample).
    const Eigen::VectorXd flat_weights = model.weights.transpose().replicate(model.samples(), 1);
    const Eigen::MatrixXd centred = (model.strides.colwise() - model.mean).array().colwise() * flat_weights.array();
    // Few strides, many dimensions: the eigenvectors of the small Gram matrix give the components.
    const Eigen::MatrixXd gram = centred.transpose() * centred;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    const Eigen::VectorXd& lambda = solver.eigenvalues();  // ascending
    const double largest = strides > 0 ? lambda[strides - 1] : 0.0;
    const double total = std::max(gram.trace(), 0.0);

    std::vector<Eigen::Index> kept;
    const Eigen::Index limit = max_components > 0 ? std::min<Eigen::Index>(max_components, strides - 1) : strides - 1;
    for (Eigen::Index k = strides - 1; k >= 0 && static_cast<Eigen::Index>(kept.size()) < limit; --k)
        if (largest > 0.0 && lambda[k] > kNegligibleVariance * largest) kept.push_back(k);

    const Eigen::Index count = static_cast<Eigen::Index>(kept.size());
    const Eigen::Index dim = model.strides.rows();
    model.components.resize(dim, count);
    model.sigma.resize(count);
    model.explained.resize(count);
    model.coefficients.resize(strides, count);
    const Eigen::VectorXd unweight = flat_weights.unaryExpr([](double w) { return w > 0.0 ? 1.0 / w : 0.0; });
    const double dof = std::sqrt(static_cast<double>(std::max<Eigen::Index>(strides - 1, 1)));
    for (Eigen::Index k = 0; k < count; ++k) {
        const Eigen::Index e = kept[static_cast<size_t>(k)];
        const double root = std::sqrt(lambda[e]);
        model.components.col(k) = (centred * solver.eigenvectors().col(e) / root).cwiseProduct(unweight);
        model.sigma[k] = root / dof;
        model.explained[k] = total > 0.0 ? lambda[e] / total : 0.0;
        // Stride i's coefficient along u_k is root * v_ik; in sigma units that is v_ik * dof.
        model.coefficients.col(k) = solver.eigenvectors().col(e) * dof;
    }
    model.mahalanobis_bound = count > 0 ? model.coefficients.rowwise().norm().maxCoeff() : 0.0;
}

// reconstruct_stride into `out`; `flat` is scratch.
void reconstruct_into(const PcaModel& model, const std::vector<double>& coefficients, int frames, int before,
                      Eigen::VectorXd& flat, Eigen::Ref<TextureMatrix> out) {
    flat = model.mean;
    const size_t given = std::min(coefficients.size(), static_cast<size_t>(model.component_count()));
    for (size_t k = 0; k < given; ++k) {
        const Eigen::Index kk = static_cast<Eigen::Index>(k);
        flat.noalias() += (coefficients[k] * model.sigma[kk]) * model.components.col(kk);
    }
    const Eigen::Map<const RowMajorMatrix> block(flat.data(), model.samples(), model.columns);
    const double step = static_cast<double>(model.length) / frames;
    for (Eigen::Index r = 0; r < out.rows(); ++r)
        interpolate_row(block, model.lead + static_cast<double>(r - before) * step, model.samples(), out.row(r));
}

std::string join_numbers(const std::vector<int>& values) {
    std::string out;
    for (int v : values) out += " " + std::to_string(v);
    return out;
}

std::string explained_note(const PcaModel& model) {
    std::string note = "components " + std::to_string(model.component_count()) + ", explained";
    char buffer[32];
    for (Eigen::Index k = 0; k < std::min<Eigen::Index>(model.explained.size(), 8); ++k) {
        std::snprintf(buffer, sizeof buffer, " %.3f", model.explained[k]);
        note += buffer;
    }
    if (model.explained.size() > 8) note += " ...";
    return note;
}

Status check_params(const PcaSynthesisParams& s) {
    if (Status joins = check_join_params(s, 0); !joins) return joins;
    for (double c : s.coefficients)
        if (!std::isfinite(c)) return engine_error("expected finite PCA coefficients");
    return Ok{};
}

}  // namespace

int PcaModel::lead_frames(int frames) const {
    if (length <= 0 || frames <= 0) return 0;
    return static_cast<int>(static_cast<long long>(lead) * frames / length);
}

Result<PcaModel> build_pca_model(const std::vector<Texture>& inputs, const std::vector<std::vector<Stride>>& strides,
                                 const PcaParams& params) {
    if (Status ok = check_inputs(inputs); !ok) return ok.error();
    if (params.margin_frames < 0)
        return engine_error("expected margin_frames >= 0, got " + std::to_string(params.margin_frames));
    if (params.max_components < 0)
        return engine_error("expected max_components >= 0, got " + std::to_string(params.max_components));
    Result<std::vector<PlacedStride>> gathered = strides_in_clip_order(inputs, strides);
    if (!gathered) return gathered.error();
    const std::vector<PlacedStride>& all = *gathered;

    PcaModel model;
    model.columns = inputs.front().column_count();
    double total = 0.0;
    int shortest = all.front().stride.length();
    for (const PlacedStride& p : all) {
        total += p.stride.length();
        shortest = std::min(shortest, p.stride.length());
    }
    model.length = std::max(1, static_cast<int>(std::lround(total / static_cast<double>(all.size()))));

    // Lead-in in samples, so the shortest stride still carries margin_frames frames once re-timed.
    const double lead =
        std::ceil(static_cast<double>(params.margin_frames) * model.length / static_cast<double>(shortest));
    const double values = static_cast<double>(all.size()) * (lead + model.length) * model.columns;
    if (values > kMaxModelValues)
        return engine_error("expected fewer or shorter strides or less margin (the model would hold " +
                            std::to_string(static_cast<long long>(values)) + " values)");
    model.lead = static_cast<int>(lead);

    model.strides.resize(static_cast<Eigen::Index>(model.samples()) * model.columns,
                         static_cast<Eigen::Index>(all.size()));
    for (size_t i = 0; i < all.size(); ++i) {
        const PlacedStride& p = all[i];
        resample_stride(inputs[static_cast<size_t>(p.clip)], p.stride, model.length, model.lead,
                        model.strides.col(static_cast<Eigen::Index>(i)));
        model.durations.push_back(p.stride.length());
        model.stride_clip.push_back(p.clip);
        model.sources.push_back(p.stride);
    }
    align_turns(inputs.front().columns, model.samples(), model.strides);
    model.weights = texture_column_weights(inputs);
    principal_components(model, params.max_components);
    return model;
}

TextureMatrix reconstruct_stride(const PcaModel& model, const std::vector<double>& coefficients, int frames,
                                 int before) {
    frames = std::max(frames, 1);
    before = std::max(before, 0);
    TextureMatrix out(before + frames, model.columns);
    Eigen::VectorXd flat;
    reconstruct_into(model, coefficients, frames, before, flat, out);
    return out;
}

double mahalanobis_distance(const std::vector<double>& coefficients) {
    double sum = 0.0;
    for (double c : coefficients) sum += c * c;
    return std::sqrt(sum);
}

std::vector<double> random_coefficients(const PcaModel& model, Random& random) {
    std::vector<double> c(static_cast<size_t>(model.component_count()));
    if (c.empty()) return c;
    const double bound = model.mahalanobis_bound;
    for (int draw = 0; draw < kMaxCoefficientDraws; ++draw) {
        for (double& v : c) v = random.normal();
        if (mahalanobis_distance(c) <= bound) return c;
    }
    // Practically unreachable (acceptance is about one half): scale the last draw inside.
    const double d = mahalanobis_distance(c);
    for (double& v : c) v *= d > 0.0 ? bound / d : 0.0;
    return c;
}

Result<MethodOutput> synthesize_pca(const MethodInput& input, const PcaSynthesisParams& params, RunControl& control) {
    const Skeleton& skeleton = input.skeleton;
    const std::vector<Texture>& inputs = input.textures;
    if (Status ok = check_textures(skeleton, inputs); !ok) return ok.error();
    if (Status ok = check_params(params); !ok) return ok.error();
    PcaParams model_params;
    model_params.margin_frames = params.overlap;
    Result<PcaModel> built_model = build_pca_model(inputs, input.strides, model_params);
    if (!built_model) return built_model.error();
    const PcaModel& model = *built_model;
    if (params.coefficients.size() > static_cast<size_t>(model.component_count()))
        return engine_error("expected at most " + std::to_string(model.component_count()) + " PCA coefficients, got " +
                            std::to_string(params.coefficients.size()));

    MethodOutput out;
    out.values.resize(params.frames, model.columns);
    out.provenance.allocate(params.frames, model.columns);  // the joiner writes into it; cleared at the end
    SeamParams seam_params;
    seam_params.blend = params.blend;
    SeamJoiner joiner(skeleton, inputs.front().columns, model.weights, seam_params);

    Random random(params.seed);
    const bool given = !params.coefficients.empty();
    std::vector<int> durations;
    std::vector<double> coefficients = params.coefficients;
    Eigen::VectorXd flat;
    TextureMatrix piece;
    double farthest = 0.0;
    int built = 0;
    while (built < params.frames) {
        if (!given) coefficients = random_coefficients(model, random);
        farthest = std::max(farthest, mahalanobis_distance(coefficients));
        const int duration = model.durations[random.index(model.durations.size())];
        durations.push_back(duration);
        const int before = std::min({params.overlap, model.lead_frames(duration), built});
        piece.resize(before + duration, model.columns);
        reconstruct_into(model, coefficients, duration, before, flat, piece);
        if (before > 0) {
            // The new stride's lead-in replaces the end of what is built, cut over joint by joint.
            const std::vector<int> cuts = joiner.join(out, built - before, piece.topRows(before), -1, 0);
            out.seams.push_back(seam_frame(built - before, cuts));
        } else if (built > 0) {
            out.seams.push_back(built);  // overlap 0: a hard cut
        }
        const int length = std::min(duration, params.frames - built);
        out.values.middleRows(built, length) = piece.middleRows(before, length);
        built += length;
        if (!control.step(built, params.frames)) return cancelled_error();
    }
    // Every sample is made: clear what the joiner wrote (it takes b for copied frames).
    out.provenance.resize(params.frames, model.columns);

    out.notes.push_back(explained_note(model));
    out.notes.push_back("stride length " + std::to_string(model.length) + " samples, " + "lead-in " +
                        std::to_string(model.lead) + ", Mahalanobis bound " + std::to_string(model.mahalanobis_bound));
    out.notes.push_back(std::string(given ? "coefficients given" : "coefficients random") + ", farthest " +
                        std::to_string(farthest));
    out.notes.push_back("durations" + join_numbers(durations));
    return out;
}

}  // namespace motex
