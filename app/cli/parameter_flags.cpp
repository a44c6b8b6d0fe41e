#include "app/cli/parameter_flags.h"

#include <algorithm>

namespace motex::cli {

namespace {

std::string flag_spelling(std::string_view name) {
    std::string flag = "--" + std::string(name);
    std::replace(flag.begin(), flag.end(), '_', '-');
    return flag;
}

const char* type_name(ParameterType type) {
    switch (type) {
        case ParameterType::Int:
            return "INT";
        case ParameterType::Uint64:
            return "UINT";
        case ParameterType::Double:
            return "NUMBER";
        case ParameterType::Bool:
            return "";
        case ParameterType::Choice:
            return "NAME";
        case ParameterType::IntList:
            return "INTS";
        case ParameterType::DoubleList:
            return "NUMBERS";
    }
    return "TEXT";
}

}  // namespace

void ParameterFlags::add_flag(CLI::App& command, const Parameter& parameter, std::string_view name, bool alias) {
    Flag& flag = m_flags.emplace_back();
    flag.parameter = &parameter;
    flag.spelling = flag_spelling(name);
    const std::string help = alias ? "same as " + flag_spelling(parameter.name) : help_text(parameter);
    if (parameter.type() == ParameterType::Bool) {
        flag.option = command.add_flag(flag.spelling, flag.given_on, help);
    } else {
        flag.option = command.add_option(flag.spelling, flag.text, help)->type_name(type_name(parameter.type()));
    }
    if (alias) flag.option->group("");  // hidden from --help
}

void ParameterFlags::add_to(CLI::App& command) {
    for (const Parameter& parameter : synthesis_parameters()) {
        add_flag(command, parameter, parameter.name, false);
        for (const std::string_view alias : parameter.aliases) add_flag(command, parameter, alias, true);
    }
}

Status ParameterFlags::apply(SynthesisSettings& settings) const {
    for (const Flag& flag : m_flags) {
        if (flag.option->count() == 0) continue;
        const bool is_bool = flag.parameter->type() == ParameterType::Bool;
        const std::string text = is_bool ? (flag.given_on ? "on" : "off") : flag.text;
        if (Status set = set_parameter(settings, flag.parameter->name, text); !set)
            return engine_error(flag.spelling + ": " + set.error().message);
    }
    return Ok{};
}

CLI::Option* ParameterFlags::option(std::string_view name) const {
    for (const Flag& flag : m_flags)
        if (flag.parameter->name == name && flag.spelling == flag_spelling(name)) return flag.option;
    return nullptr;
}

}  // namespace motex::cli
