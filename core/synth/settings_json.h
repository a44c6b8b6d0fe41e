#pragma once
// SynthesisSettings as JSON, from the parameter table (core/synth/settings.h): the CLI report's
// "parameters" and the project file's "synthesis". Each parameter is a JSON value of its type
// (number, true/false, a name, an array of numbers) under its table name.
#include <nlohmann/json.hpp>
#include <string_view>

#include "core/synth/settings.h"

namespace motex {

// Every parameter of the table, and "boundaries" (the stride marks of each clip).
nlohmann::json settings_json(const SynthesisSettings& settings);
nlohmann::json parameter_json(const SynthesisSettings& settings, const Parameter& parameter);

// Sets parameter `name` (or an alias) from its JSON value, through the same checks as
// set_parameter; a name given as a string is read as that parameter's text ("tile", "on").
// On failure `settings` is unchanged and the error says what was expected.
Status set_parameter_json(SynthesisSettings& settings, std::string_view name, const nlohmann::json& value);

}  // namespace motex
