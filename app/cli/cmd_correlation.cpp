// `motex-cli correlation`: Pearson correlation between the texture's channels (paper Sec. 4).
#include <fmt/format.h>

#include <memory>

#include "app/cli/commands.h"
#include "core/analysis/correlation.h"
#include "core/io/atomic_file.h"
#include "core/io/png.h"
#include "core/plot/pictures.h"
#include "core/texture.h"

namespace motex::cli {

namespace {

struct CorrelationOptions {
    InputOptions input;
    std::string csv;
    std::string png;
    bool absolute = false;
    int top = 10;
    int cell_pixels = 0;
};

std::vector<std::string> column_names(const Motion& motion, const Texture& texture) {
    std::vector<std::string> names;
    for (const TextureColumn& column : texture.columns) names.push_back(texture_column_name(motion.skeleton, column));
    return names;
}

// Names are quoted as RFC 4180 wants when they hold a comma or quote.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string correlation_csv(const Eigen::MatrixXd& rho, const std::vector<std::string>& names) {
    std::string out = "channel";
    for (const std::string& name : names) out += "," + csv_field(name);
    out += "\n";
    for (Eigen::Index r = 0; r < rho.rows(); ++r) {
        out += csv_field(names[static_cast<std::size_t>(r)]);
        for (Eigen::Index c = 0; c < rho.cols(); ++c) out += fmt::format(",{:.6f}", rho(r, c));
        out += "\n";
    }
    return out;
}

int run_correlation(const CorrelationOptions& options) {
    Result<Motion> motion = load_motion(options.input.file, options.input.load_options());
    if (!motion) return report(motion.error());
    print_warnings(*motion);
    const Texture texture = make_texture(*motion);
    const Eigen::MatrixXd rho = pearson_correlation(texture.values);
    const std::vector<std::string> names = column_names(*motion, texture);

    fmt::print("{} texture columns of {} frames; the {} most correlated pairs:\n", rho.rows(), texture.frame_count(),
               options.top);
    for (const CorrelationPair& pair : top_correlations(rho, options.top))
        fmt::print("  {:+.3f}  {} ~ {}\n", pair.rho, names[size_t(pair.a)], names[size_t(pair.b)]);
    if (!options.csv.empty()) {
        if (Status saved = write_file_atomic(options.csv, correlation_csv(rho, names)); !saved)
            return report(saved.error());
        fmt::print("wrote {}\n", options.csv);
    }
    if (!options.png.empty()) {
        const int cell = options.cell_pixels > 0 ? options.cell_pixels : default_channel_pixels(rho.rows());
        const Picture picture = correlation_picture(rho, options.absolute, cell);
        if (Status saved = write_png(options.png, picture.rgba, picture.width, picture.height); !saved)
            return report(saved.error());
        fmt::print("wrote {} ({}x{}, {} pixels per channel)\n", options.png, picture.width, picture.height, cell);
    }
    return kExitOk;
}

}  // namespace

Command add_correlation_command(CLI::App& app) {
    auto options = std::make_shared<CorrelationOptions>();
    CLI::App* command = app.add_subcommand(
        "correlation", "Pearson correlation of every pair of texture channels: top pairs, CSV matrix, PNG heatmap");
    options->input.add_engine_options_to(*command);
    command->add_option("--csv", options->csv, "Write the matrix as CSV (first row and column: channel names)");
    command->add_option("--png", options->png,
                        "Write the heatmap (rows and columns in texture order; blue -1, red +1)");
    command->add_flag("--absolute", options->absolute, "Heatmap of |rho| on the sequential map");
    command->add_option("--top", options->top, "How many pairs to print (default 10)")->check(CLI::Range(0, 100000));
    command
        ->add_option("--cell-pixels", options->cell_pixels, "Pixels per channel in the PNG (default: ~600 px in all)")
        ->check(CLI::Range(1, 64));
    return {command, [options]() { return run_correlation(*options); }};
}

}  // namespace motex::cli
