#pragma once
// A modal popup that shows why something failed (a file that would not load). The app keeps
// running with whatever document it had (STYLE.md rule 15).
#include <string>

namespace motex::app {

class ErrorPopup {
public:
    // Queues a popup; it opens on the next gui() call.
    void show(std::string title, std::string message);
    void gui();
    bool is_pending() const { return m_pending || m_open; }
    // The message shown (or about to be); "" when no popup is up.
    const std::string& message() const { return is_pending() && !m_dismissed ? m_message : kNone; }
    // Closes it as the OK button would, on the next gui() (scripts acknowledge errors this way).
    void dismiss() {
        m_dismissed = m_open;
        m_pending = false;
    }

private:
    static inline const std::string kNone;
    std::string m_title;
    std::string m_message;
    bool m_pending = false;
    bool m_open = false;
    bool m_dismissed = false;  // dismiss() while open: ImGui's popup still has to be closed
};

}  // namespace motex::app
