#pragma once
// Progress on a terminal for long runs: one line on stderr rewritten in place while the work
// goes on ("  synthesizing  42%"), erased when it ends. Only when stderr is a terminal: a
// pipeline that captures stderr gets no carriage-return noise.
#include <string>

#include "core/synth/synthesis.h"

namespace motex::cli {

// True when stderr is a terminal (progress is shown).
bool progress_wanted();

// The one progress line; does nothing when stderr is not a terminal.
class ProgressLine {
public:
    ProgressLine();
    ~ProgressLine() { clear(); }
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    void show(const std::string& text);
    void clear();  // before anything else is printed to the terminal

private:
    bool m_enabled = false;
    std::size_t m_shown = 0;  // characters on the line now
};

// Runs synthesize(clips, settings) and, on a terminal, shows its progress as "LABEL NN%" once
// it has run for 0.3 s (short runs print nothing).
Result<SynthesisResult> synthesize_with_progress(const std::vector<Motion>& clips, const SynthesisSettings& settings,
                                                 const std::string& label);

}  // namespace motex::cli
