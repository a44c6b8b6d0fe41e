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

private:
    std::string m_title;
    std::string m_message;
    bool m_pending = false;
    bool m_open = false;
};

}  // namespace motex::app
