#include "app/cli/progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <future>

namespace motex::cli {

namespace {

constexpr auto kQuietStart = std::chrono::milliseconds(300);  // runs shorter than this show nothing
constexpr auto kRefresh = std::chrono::milliseconds(100);

std::string percent_text(const std::string& label, double progress) {
    return "  " + label + " " + std::to_string(static_cast<int>(progress * 100.0)) + "%";
}

}  // namespace

bool progress_wanted() { return isatty(STDERR_FILENO) == 1; }

ProgressLine::ProgressLine() : m_enabled(progress_wanted()) {}

void ProgressLine::show(const std::string& text) {
    if (!m_enabled) return;
    const std::size_t pad = m_shown > text.size() ? m_shown - text.size() : 0;
    std::fprintf(stderr, "\r%s%*s", text.c_str(), static_cast<int>(pad), "");
    std::fflush(stderr);
    m_shown = text.size();
}

void ProgressLine::clear() {
    if (!m_enabled || m_shown == 0) return;
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(m_shown), "");
    std::fflush(stderr);
    m_shown = 0;
}

Result<SynthesisResult> synthesize_with_progress(const std::vector<Motion>& clips, const SynthesisSettings& settings,
                                                 const std::string& label) {
    if (!progress_wanted()) return synthesize(clips, settings);
    RunControl control;
    std::future<Result<SynthesisResult>> run =
        std::async(std::launch::async, [&] { return synthesize(clips, settings, &control); });
    if (run.wait_for(kQuietStart) == std::future_status::ready) return run.get();
    ProgressLine line;
    do {
        line.show(percent_text(label, control.progress()));
    } while (run.wait_for(kRefresh) != std::future_status::ready);
    line.clear();
    return run.get();
}

}  // namespace motex::cli
