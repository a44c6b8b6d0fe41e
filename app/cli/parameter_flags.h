#pragma once
// The synthesis parameters as motex-cli flags, all from the one table (core/synth/settings.h):
// --NAME with '_' spelled '-', its help line with range and default, and the spellings of
// before the table (--strides, --pca-coeffs, --reference) as hidden aliases, so pipelines that
// use them keep working. `synth` and `batch` share them.
#include <CLI/CLI.hpp>
#include <deque>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/synth/settings.h"

namespace motex::cli {

class ParameterFlags {
public:
    // Adds one flag per parameter of the table (and one per alias) to `command`.
    void add_to(CLI::App& command);
    // Sets every parameter given on the command line, in the table's order; the error names the
    // flag as typed ("--pca-coeffs: expected pca_coefficients as ...").
    Status apply(SynthesisSettings& settings) const;
    // The option of parameter `name` (for excludes); null when there is none.
    CLI::Option* option(std::string_view name) const;

private:
    struct Flag {
        const Parameter* parameter = nullptr;
        std::string spelling;   // "--pca-coeffs"
        std::string text;       // the value given
        bool given_on = false;  // for on/off parameters, which are flags without a value
        CLI::Option* option = nullptr;
    };
    void add_flag(CLI::App& command, const Parameter& parameter, std::string_view name, bool alias);

    std::deque<Flag> m_flags;  // CLI11 keeps pointers to `text` and `given_on`
};

}  // namespace motex::cli
