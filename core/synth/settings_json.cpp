#include "core/synth/settings_json.h"

#include <type_traits>

namespace motex {

namespace {

template <class T>
nlohmann::json value_json(const Parameter& parameter, const T& value) {
    if constexpr (std::is_enum_v<T>)
        return std::string(parameter.choices.at(static_cast<std::size_t>(value)));
    else
        return value;
}

// The JSON value as the text set_parameter reads: numbers as JSON spells them, true/false as
// on/off, arrays as comma-separated lists.
Result<std::string> json_text(std::string_view name, const nlohmann::json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return std::string(value.get<bool>() ? "on" : "off");
    if (value.is_number()) return value.dump();
    if (value.is_array()) {
        std::string text;
        for (const nlohmann::json& entry : value) {
            if (!entry.is_number())
                return engine_error("expected " + std::string(name) + " to hold numbers, got " + entry.dump());
            text += (text.empty() ? "" : ",") + entry.dump();
        }
        return text;
    }
    return engine_error("expected " + std::string(name) + " to be a number, a name, true/false or an array, got " +
                        value.dump());
}

}  // namespace

nlohmann::json parameter_json(const SynthesisSettings& settings, const Parameter& parameter) {
    return std::visit([&](auto field) { return value_json(parameter, settings.*field); }, parameter.field);
}

nlohmann::json settings_json(const SynthesisSettings& settings) {
    nlohmann::json out = nlohmann::json::object();
    for (const Parameter& p : synthesis_parameters()) out[std::string(p.name)] = parameter_json(settings, p);
    out["boundaries"] = settings.boundaries;
    return out;
}

Status set_parameter_json(SynthesisSettings& settings, std::string_view name, const nlohmann::json& value) {
    Result<std::string> text = json_text(name, value);
    if (!text) return text.error();
    return set_parameter(settings, name, *text);
}

}  // namespace motex
