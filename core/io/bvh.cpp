#include "core/io/bvh.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <unordered_set>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/text_scanner.h"

namespace motex {

namespace {

constexpr int kMaxChannelsPerJoint = 6;
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr const char* kChannelList = "Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation";

// ---------------------------------------------------------------------------------------
// Reading: text -> RawBvh (the file as written) -> Motion (the engine's model).

struct RawJoint {
    std::string name;  // empty for an end site until the whole hierarchy is known
    int parent = -1;
    Vec3 offset{0.0};
    std::vector<ChannelType> channels;
    bool is_end_site = false;
    bool has_offset = false;
    bool has_channels = false;
};

struct RawBvh {
    std::vector<RawJoint> joints;
    int channel_count = 0;
    double frame_time = 0.0;
    std::vector<double> values;  // rows x channel_count, row-major
    long long rows = 0;
    std::vector<std::string> warnings;
};

bool equals_ignore_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
        if (lower(a[i]) != lower(b[i])) return false;
    }
    return true;
}

bool starts_with_ignore_case(std::string_view text, std::string_view prefix) {
    return text.size() >= prefix.size() && equals_ignore_case(text.substr(0, prefix.size()), prefix);
}

std::string_view trim_blanks(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

// A joint name is the rest of its line, so the writer could not give back a name holding a
// line break, a brace (a last '{' is taken for the block's) or another control character
// (the reader trims \v and \f at its ends, and tabs read as separators elsewhere): the
// reader refuses those, the writer too, and whatever one writes the other reads unchanged.
size_t first_unwritable_byte(std::string_view name) {
    for (size_t i = 0; i < name.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(name[i]);
        if (c < 0x20 || c == 0x7f || c == '{' || c == '}') return i;
    }
    return std::string_view::npos;
}

// How a token reads in a message; an empty token means the input ran out.
std::string describe(std::string_view token) { return token.empty() ? std::string("end of file") : quote_token(token); }

std::optional<ChannelType> parse_channel_name(std::string_view token) {
    for (int c = 0; c < 6; ++c)
        if (equals_ignore_case(token, channel_name(static_cast<ChannelType>(c)))) return static_cast<ChannelType>(c);
    return std::nullopt;
}

// The rotation channels in file order, then the axes the joint does not rotate about.
RotationOrder rotation_order_of(const std::vector<ChannelType>& channels) {
    RotationOrder order;
    bool used[3] = {false, false, false};
    int n = 0;
    for (ChannelType c : channels) {
        if (!is_rotation(c)) continue;
        const Axis a = channel_axis(c);
        order.axes[n++] = a;
        used[static_cast<int>(a)] = true;
    }
    for (int a = 0; a < 3; ++a)
        if (!used[a]) order.axes[n++] = static_cast<Axis>(a);
    return order;
}

// An upper bound of the rows: one per line, whatever the line ends are.
size_t count_lines(std::string_view text) {
    size_t lines = 1;
    for (size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) ++lines;
    return lines;
}

class BvhReader {
public:
    BvhReader(std::string_view text, const std::string& file) : m_text(text), m_scan(text, file) {}

    Status read(RawBvh& out) {
        m_raw = &out;
        if (Status s = read_hierarchy(); !s) return s;
        if (Status s = read_motion_header(); !s) return s;
        return read_rows();
    }

private:
    // HIERARCHY, then ROOT blocks until MOTION. Iterative (a stack of open joints) so a
    // deeply nested hostile file cannot overflow the call stack.
    Status read_hierarchy() {
        TextLocation at;
        std::string_view token = m_scan.next_token(&at);
        if (!equals_ignore_case(token, "HIERARCHY"))
            return m_scan.error_at(at, "expected HIERARCHY, found " + describe(token));
        std::vector<int> open;
        for (;;) {
            token = m_scan.next_token(&at);
            if (open.empty()) {
                if (equals_ignore_case(token, "ROOT")) {
                    if (Status s = begin_joint(-1, "ROOT", open); !s) return s;
                } else if (equals_ignore_case(token, "MOTION")) {
                    if (m_raw->joints.empty()) return m_scan.error_at(at, "expected ROOT before MOTION");
                    return finish_hierarchy(at);
                } else {
                    return m_scan.error_at(at, "expected ROOT or MOTION, found " + describe(token));
                }
                continue;
            }
            const int current = open.back();
            if (equals_ignore_case(token, "OFFSET")) {
                if (Status s = read_offset(current, at); !s) return s;
            } else if (equals_ignore_case(token, "CHANNELS")) {
                if (Status s = read_channels(current, at); !s) return s;
            } else if (equals_ignore_case(token, "JOINT")) {
                if (Status s = begin_joint(current, "JOINT", open); !s) return s;
            } else if (equals_ignore_case(token, "End")) {
                if (Status s = read_end_site(current); !s) return s;
            } else if (token == "}") {
                if (!m_raw->joints[current].has_offset)
                    return m_scan.error_at(at,
                                           "expected OFFSET in joint '" + m_raw->joints[current].name + "' before '}'");
                open.pop_back();
            } else if (equals_ignore_case(token, "ROOT") || equals_ignore_case(token, "MOTION") || token.empty()) {
                return m_scan.error_at(
                    at, "expected '}' to close joint '" + m_raw->joints[current].name + "', found " + describe(token));
            } else {
                return m_scan.error_at(at,
                                       "expected OFFSET, CHANNELS, JOINT, End Site or '}', found " + describe(token));
            }
        }
    }

    Status finish_hierarchy(TextLocation motion_at) {
        for (const RawJoint& j : m_raw->joints) m_raw->channel_count += static_cast<int>(j.channels.size());
        if (m_raw->channel_count == 0)
            return m_scan.error_at(motion_at, "expected at least one channel in the hierarchy");
        return Ok{};
    }

    // The name is the rest of the line ("JOINT Left Hand:1.2"); a '{' may end the line.
    Status begin_joint(int parent, const char* keyword, std::vector<int>& open) {
        m_scan.skip_blanks();
        const TextLocation name_at = m_scan.location();
        std::string_view name = m_scan.rest_of_line();
        bool brace_on_line = false;
        if (!name.empty() && name.back() == '{') {
            name = trim_blanks(name.substr(0, name.size() - 1));
            brace_on_line = true;
        }
        if (name.empty()) return m_scan.error_at(name_at, std::string("expected a joint name after ") + keyword);
        if (const size_t bad = first_unwritable_byte(name); bad != std::string_view::npos)
            return m_scan.error_at({name_at.line, name_at.column + int(bad)},
                                   "expected a joint name without control characters or braces, found " +
                                       quote_token(name.substr(bad, 1)) + " in " + quote_token(name));
        if (!m_names.insert(std::string(name)).second)
            return m_scan.error_at(name_at,
                                   "expected a unique joint name, found " + quote_token(name) + " a second time");
        if (!brace_on_line)
            if (Status s = expect_open_brace(std::string(keyword) + " " + quote_token(name)); !s) return s;
        RawJoint joint;
        joint.name = std::string(name);
        joint.parent = parent;
        m_raw->joints.push_back(std::move(joint));
        open.push_back(static_cast<int>(m_raw->joints.size()) - 1);
        return Ok{};
    }

    Status expect_open_brace(const std::string& after) {
        TextLocation at;
        const std::string_view token = m_scan.next_token(&at);
        if (token != "{") return m_scan.error_at(at, "expected '{' after " + after + ", found " + describe(token));
        return Ok{};
    }

    Status read_number(double& out) {
        TextLocation at;
        const std::string_view token = m_scan.next_token(&at);
        if (!parse_double(token, out)) return m_scan.error_at(at, "expected a number, found " + describe(token));
        return Ok{};
    }

    Status read_offset(int joint, TextLocation keyword_at) {
        RawJoint& j = m_raw->joints[joint];
        if (j.has_offset)
            return m_scan.error_at(keyword_at, "expected one OFFSET per joint, found a second in '" + j.name + "'");
        for (int k = 0; k < 3; ++k)
            if (Status s = read_number(j.offset[k]); !s) return s;
        j.has_offset = true;
        return Ok{};
    }

    Status read_channels(int joint, TextLocation keyword_at) {
        RawJoint& j = m_raw->joints[joint];
        if (j.has_channels)
            return m_scan.error_at(keyword_at,
                                   "expected one CHANNELS line per joint, found a second in '" + j.name + "'");
        TextLocation at;
        const std::string_view count_token = m_scan.next_token(&at);
        long long count = 0;
        if (!parse_int(count_token, count))
            return m_scan.error_at(at, "expected a channel count, found " + describe(count_token));
        if (count < 0 || count > kMaxChannelsPerJoint)
            return m_scan.error_at(at, "expected 0 to 6 channels, found " + std::string(count_token));
        for (long long i = 0; i < count; ++i) {
            const std::string_view token = m_scan.next_token(&at);
            const std::optional<ChannelType> channel = parse_channel_name(token);
            if (!channel)
                return m_scan.error_at(
                    at, std::string("expected a channel name (") + kChannelList + "), found " + describe(token));
            if (std::find(j.channels.begin(), j.channels.end(), *channel) != j.channels.end())
                return m_scan.error_at(
                    at, "expected distinct channels, found " + quote_token(token) + " twice in '" + j.name + "'");
            j.channels.push_back(*channel);
        }
        j.has_channels = true;
        return Ok{};
    }

    // "End Site { OFFSET x y z }", a leaf without channels.
    Status read_end_site(int parent) {
        m_scan.skip_blanks();
        const TextLocation site_at = m_scan.location();
        std::string_view rest = m_scan.rest_of_line();
        bool brace_on_line = false;
        if (!rest.empty() && rest.back() == '{') {
            rest = trim_blanks(rest.substr(0, rest.size() - 1));
            brace_on_line = true;
        }
        if (!equals_ignore_case(rest, "Site"))
            return m_scan.error_at(site_at, "expected 'Site' after End, found " + describe(rest));
        if (!brace_on_line)
            if (Status s = expect_open_brace("End Site"); !s) return s;
        RawJoint site;
        site.parent = parent;
        site.is_end_site = true;
        for (;;) {
            TextLocation at;
            const std::string_view token = m_scan.next_token(&at);
            if (equals_ignore_case(token, "OFFSET") && !site.has_offset) {
                for (int k = 0; k < 3; ++k)
                    if (Status s = read_number(site.offset[k]); !s) return s;
                site.has_offset = true;
            } else if (token == "}" && site.has_offset) {
                break;
            } else {
                return m_scan.error_at(at, std::string(site.has_offset ? "expected '}'" : "expected OFFSET") +
                                               " in the End Site of '" + m_raw->joints[parent].name + "', found " +
                                               describe(token));
            }
        }
        m_raw->joints.push_back(std::move(site));
        return Ok{};
    }

    // `label` ("Frames:") as one token, as two ("Frames" ":"), or glued to its value
    // ("Frames:518"), starting at `token`; leaves a glued value in `glued`.
    bool read_label(std::string_view token, std::string_view label, std::string_view& glued) {
        const std::string_view bare = label.substr(0, label.size() - 1);
        glued = {};
        if (equals_ignore_case(token, label)) return true;
        if (equals_ignore_case(token, bare)) {
            if (!m_scan.at_line_end() && m_scan.peek_token() == ":") {
                m_scan.next_token();
                return true;
            }
            return false;
        }
        if (starts_with_ignore_case(token, label)) {
            glued = token.substr(label.size());
            return true;
        }
        return false;
    }

    // The value after a label, on the label's line. A glued value is reported at its label.
    std::string_view label_value(std::string_view glued, TextLocation& at) {
        if (!glued.empty()) return glued;
        return m_scan.next_token_on_line(&at);
    }

    Status expect_line_end(const char* after) {
        if (m_scan.at_line_end()) return Ok{};
        TextLocation at;
        const std::string_view token = m_scan.next_token_on_line(&at);
        return m_scan.error_at(
            at, std::string("expected the end of the line after ") + after + ", found " + describe(token));
    }

    Status read_motion_header() {
        TextLocation at;
        std::string_view glued;
        std::string_view token = m_scan.next_token(&at);
        if (!read_label(token, "Frames:", glued))
            return m_scan.error_at(at, "expected 'Frames:', found " + describe(token));
        token = label_value(glued, at);
        if (!parse_int(token, m_declared_frames) || m_declared_frames < 0)
            return m_scan.error_at(at, "expected a frame count, found " + describe(token));
        m_declared_frames_at = at;
        if (Status s = expect_line_end("the frame count"); !s) return s;

        token = m_scan.next_token(&at);
        const TextLocation frame_at = at;
        if (!equals_ignore_case(token, "Frame") || !read_label(m_scan.next_token_on_line(&at), "Time:", glued))
            return m_scan.error_at(frame_at, "expected 'Frame Time:', found " + describe(token));
        token = label_value(glued, at);
        double frame_time = 0.0;
        if (!parse_double(token, frame_time) || !(frame_time > 0.0) || !std::isfinite(1.0 / frame_time))
            return m_scan.error_at(at, "expected a positive frame time, found " + describe(token));
        m_raw->frame_time = frame_time;
        return expect_line_end("the frame time");
    }

    // One frame per non-blank line, exactly channel_count numbers each. Only the last row may
    // be incomplete (the recorder stopped mid-write): it is left out with a warning.
    Status read_rows() {
        const size_t channels = static_cast<size_t>(m_raw->channel_count);
        const size_t data_bytes = m_scan.remaining();
        // A value takes at least one character and one separator: the text bounds the rows
        // however large Frames: claims to be.
        const size_t max_rows = (data_bytes / 2 + 1) / channels + 1;
        m_raw->values.reserve(std::min(count_lines(m_text.substr(m_scan.offset())), max_rows) * channels);
        TextLocation row_at;
        while (!m_scan.at_end()) {
            row_at = m_scan.location();
            size_t found = 0;
            TextLocation first_extra;
            for (;;) {
                TextLocation at;
                const std::string_view token = m_scan.next_token_on_line(&at);
                if (token.empty()) break;
                double value = 0.0;
                if (!parse_double(token, value)) {
                    if (could_start_a_number(token) && m_scan.at_end())
                        return leave_out_cut_row(row_at, cut_values_text(found));
                    return m_scan.error_at(at, "expected a number, found " + quote_token(token));
                }
                if (++found == channels + 1) first_extra = at;
                if (found <= channels) m_raw->values.push_back(value);
            }
            if (found != channels) {
                const TextLocation row_end = m_scan.location();
                if (found < channels && m_scan.at_end()) return leave_out_cut_row(row_at, cut_values_text(found));
                const std::string message = "expected " + std::to_string(channels) + " values in frame " +
                                            std::to_string(m_raw->rows + 1) + ", found " + std::to_string(found);
                return m_scan.error_at(found > channels ? first_extra : row_end, message);
            }
            ++m_raw->rows;
        }
        if (ends_inside_last_value() && m_raw->rows < m_declared_frames) {
            --m_raw->rows;
            return leave_out_cut_row(row_at, "the file ends inside its last value");
        }
        if (m_raw->rows == 0 && m_declared_frames > 0)
            return m_scan.error_at(m_declared_frames_at,
                                   "expected a frame count the data can hold, found " + declared_against_rows());
        warn_declared_frames();
        return Ok{};
    }

    std::string cut_values_text(size_t found) const {
        return std::to_string(found) + " of " + std::to_string(m_raw->channel_count) + " values";
    }

    // A row whose last value has no separator after it may be cut inside that number; when
    // Frames: promises more rows than the file holds, it is taken for cut.
    bool ends_inside_last_value() const {
        if (m_text.empty() || m_raw->rows == 0) return false;
        const char last = m_text.back();
        return last != '\n' && last != '\r' && last != ' ' && last != '\t' && last != '\v' && last != '\f';
    }

    Status leave_out_cut_row(TextLocation row_at, const std::string& how) {
        const long long kept = m_raw->rows;
        m_raw->values.resize(size_t(kept) * size_t(m_raw->channel_count));
        if (kept == 0)
            return m_scan.error_at(row_at,
                                   "expected at least one complete frame, the only frame is cut short (" + how + ")");
        std::string message = "the last frame is cut short (" + how + "); kept " + std::to_string(kept) + " frames";
        if (m_declared_frames != kept + 1) message += " (Frames: says " + std::to_string(m_declared_frames) + ")";
        m_raw->warnings.push_back(format_warning(m_scan.file(), message, row_at.line));
        return Ok{};
    }

    // The rows win over Frames: (a capture stopped early holds any part of what its header
    // promised; the count never sizes an allocation), with a warning when they disagree.
    void warn_declared_frames() {
        if (m_declared_frames == m_raw->rows) return;
        m_raw->warnings.push_back(format_warning(
            m_scan.file(), "Frames: says " + declared_against_rows() + "; using " + std::to_string(m_raw->rows),
            m_declared_frames_at.line, m_declared_frames_at.column));
    }

    std::string declared_against_rows() const {
        return std::to_string(m_declared_frames) + " frames but the file holds " + std::to_string(m_raw->rows) +
               " rows";
    }

    std::string_view m_text;
    TextScanner m_scan;
    RawBvh* m_raw = nullptr;
    std::unordered_set<std::string> m_names;
    long long m_declared_frames = 0;
    TextLocation m_declared_frames_at;
};

// "<parent>_end", then "_end2", ... for further end sites of the same parent; never a
// name the file already uses.
void name_end_sites(std::vector<RawJoint>& joints) {
    std::unordered_set<std::string> names;
    for (const RawJoint& j : joints)
        if (!j.is_end_site) names.insert(j.name);
    std::vector<int> sites_per_parent(joints.size(), 0);
    for (RawJoint& j : joints) {
        if (!j.is_end_site) continue;
        const std::string base = joints[j.parent].name + "_end";
        int n = ++sites_per_parent[j.parent];
        std::string name = n == 1 ? base : base + std::to_string(n);
        while (names.count(name)) name = base + std::to_string(++n);
        names.insert(name);
        j.name = std::move(name);
    }
}

Result<Motion> build_motion(RawBvh& raw, const std::string& file) {
    name_end_sites(raw.joints);
    Motion motion;
    motion.skeleton.joints.reserve(raw.joints.size());
    for (RawJoint& r : raw.joints) {
        Joint joint;
        joint.name = std::move(r.name);
        joint.parent = r.parent;
        joint.offset = r.offset;
        joint.is_end_site = r.is_end_site;
        if (!r.is_end_site) joint.rotation_order = rotation_order_of(r.channels);
        joint.channels = std::move(r.channels);
        motion.skeleton.joints.push_back(std::move(joint));
    }
    motion.skeleton.assign_columns();

    motion.frames.resize(static_cast<Eigen::Index>(raw.rows), raw.channel_count);
    if (!raw.values.empty()) std::memcpy(motion.frames.data(), raw.values.data(), raw.values.size() * sizeof(double));
    motion.fps = 1.0 / raw.frame_time;
    // From the posed character: some exporters' rest poses are not standing (Bandai's bones
    // all point along X at rest), while every clip's frames show a person.
    motion.up_axis = detect_up_axis(motion);
    motion.unit = detect_unit(motion);
    motion.source_format = "bvh";
    motion.warnings = std::move(raw.warnings);
    motion.unwrap_angles();
    if (Status valid = motion.validate(); !valid)
        return make_error(file, "expected a consistent motion: " + valid.error().message);
    return motion;
}

// ---------------------------------------------------------------------------------------
// Writing.

void append_chars(std::string& out, const char* first, const char* last) {
    out.append(first, static_cast<size_t>(last - first));
}

// Shortest text that reads back as exactly `v`, without exponent, at least 6 decimals.
void append_exact(std::string& out, double v) {
    char buffer[512];
    auto six = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 6);
    double back = 0.0;
    if (six.ec == std::errc() && parse_double(std::string_view(buffer, size_t(six.ptr - buffer)), back) && back == v) {
        append_chars(out, buffer, six.ptr);
        return;
    }
    auto shortest = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed);
    append_chars(out, buffer, shortest.ptr);
}

void append_fixed6(std::string& out, double v) {
    char buffer[512];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 6);
    append_chars(out, buffer, result.ptr);
}

// Indents stop growing past kMaxIndent tabs: a chain of 100000 joints would otherwise take
// gigabytes of tabs (the reader ignores indentation; real skeletons nest about 10 deep).
constexpr int kMaxIndent = 64;
void append_indent(std::string& out, int depth) { out.append(static_cast<size_t>(std::min(depth, kMaxIndent)), '\t'); }

// The joint's channels in the order to write them: its list order, except that rotation
// channels follow rotation_order (an ASF joint lists "rx ry rz" yet composes Z*Y*X).
std::vector<int> written_channel_order(const Joint& joint) {
    std::vector<int> rotation_slots, rotation_channels;
    for (int i = 0; i < static_cast<int>(joint.channels.size()); ++i)
        if (is_rotation(joint.channels[i])) rotation_slots.push_back(i);
    for (Axis axis : joint.rotation_order.axes)
        for (int i : rotation_slots)
            if (channel_axis(joint.channels[i]) == axis) rotation_channels.push_back(i);
    std::vector<int> order;
    size_t next_rotation = 0;
    for (int i = 0; i < static_cast<int>(joint.channels.size()); ++i)
        order.push_back(is_rotation(joint.channels[i]) ? rotation_channels[next_rotation++] : i);
    return order;
}

class BvhWriter {
public:
    explicit BvhWriter(const Motion& motion) : m_motion(motion), m_children(motion.skeleton.joints.size()) {
        const Skeleton& s = motion.skeleton;
        for (int j = 0; j < s.joint_count(); ++j)
            if (s.joints[j].parent >= 0) m_children[s.joints[j].parent].push_back(j);
    }

    std::string write() {
        m_out += "HIERARCHY\n";
        const Skeleton& s = m_motion.skeleton;
        for (int j = 0; j < s.joint_count(); ++j)
            if (s.joints[j].parent < 0) write_tree(j);
        write_motion();
        return std::move(m_out);
    }

private:
    struct WrittenColumns {
        int first_column;
        std::vector<int> order;
    };

    void write_offset(const Vec3& offset, int depth) {
        append_indent(m_out, depth);
        m_out += "OFFSET";
        for (int k = 0; k < 3; ++k) {
            m_out += ' ';
            append_exact(m_out, offset[k]);
        }
        m_out += '\n';
    }

    // Depth first from `root`, with an explicit stack: a hierarchy may nest 100000 joints.
    void write_tree(int root) {
        struct Step {
            int joint;
            int depth;
            bool closing;  // write the joint's '}' (its children are written)
        };
        std::vector<Step> stack{{root, 0, false}};
        while (!stack.empty()) {
            const Step step = stack.back();
            stack.pop_back();
            if (step.closing) {
                append_indent(m_out, step.depth);
                m_out += "}\n";
                continue;
            }
            const bool end_site = open_joint(step.joint, step.depth);
            stack.push_back({step.joint, step.depth, true});
            if (end_site) continue;
            const std::vector<int>& children = m_children[step.joint];
            for (auto it = children.rbegin(); it != children.rend(); ++it)
                stack.push_back({*it, step.depth + 1, false});
        }
    }

    // Writes the joint's header, OFFSET and CHANNELS; true for an End Site (no children).
    bool open_joint(int index, int depth) {
        const Joint& joint = m_motion.skeleton.joints[index];
        const bool end_site =
            joint.is_end_site && joint.channels.empty() && m_children[index].empty() && joint.parent >= 0;
        append_indent(m_out, depth);
        if (end_site) {
            m_out += "End Site\n";
        } else {
            m_out += joint.parent < 0 ? "ROOT " : "JOINT ";
            m_out += joint.name;
            m_out += '\n';
        }
        append_indent(m_out, depth);
        m_out += "{\n";
        write_offset(joint.offset, depth + 1);
        if (!end_site) {
            const std::vector<int> order = written_channel_order(joint);
            append_indent(m_out, depth + 1);
            m_out += "CHANNELS " + std::to_string(order.size());
            for (int i : order) {
                m_out += ' ';
                m_out += channel_name(joint.channels[i]);
            }
            m_out += '\n';
            m_columns.push_back({joint.first_column, order});
        }
        return end_site;
    }

    void write_motion() {
        m_out += "MOTION\nFrames: " + std::to_string(m_motion.frame_count()) + "\nFrame Time: ";
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, 1.0 / m_motion.fps);
        append_chars(m_out, buffer, result.ptr);
        m_out += '\n';
        m_out.reserve(m_out.size() + size_t(m_motion.frame_count()) * size_t(m_motion.channel_count()) * 11);
        for (int t = 0; t < m_motion.frame_count(); ++t) {
            const double* row = m_motion.frames.data() + Eigen::Index(t) * m_motion.frames.cols();
            bool first = true;
            for (const WrittenColumns& joint : m_columns)
                for (int i : joint.order) {
                    if (!first) m_out += ' ';
                    first = false;
                    append_fixed6(m_out, row[joint.first_column + i]);
                }
            m_out += '\n';
        }
    }

    const Motion& m_motion;
    std::vector<std::vector<int>> m_children;
    std::vector<WrittenColumns> m_columns;  // in written order
    std::string m_out;
};

bool is_identity(const Quat& q) { return std::abs(std::abs(q.w) - 1.0) < 1e-12; }

Status check_joint_name(const std::string& name) {
    if (name.empty()) return engine_error("a joint has an empty name");
    if (const size_t bad = first_unwritable_byte(name); bad != std::string::npos)
        return engine_error("joint name " + quote_token(name) + " holds " + quote_token(name.substr(bad, 1)) +
                            " (a BVH joint name holds no control characters or braces)");
    if (trim_blanks(name).size() != name.size())
        return engine_error("joint name " + quote_token(name) + " starts or ends with a blank");
    return Ok{};
}

}  // namespace

Result<Motion> parse_bvh(std::string_view text, const std::string& file) {
    if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
    RawBvh raw;
    BvhReader reader(text, file);
    if (Status s = reader.read(raw); !s) return s.error();
    return build_motion(raw, file);
}

Result<Motion> load_bvh(const std::string& path) {
    std::string text;
    if (Status status = read_text_file(path, text); !status) return status.error();
    return parse_bvh(text, path);
}

Status check_bvh_writable(const Motion& motion) {
    if (Status valid = motion.validate(); !valid) return valid;
    for (const Joint& joint : motion.skeleton.joints) {
        if (!is_identity(joint.axis))
            return engine_error("joint '" + joint.name +
                                "' has a non-identity axis (bake it into the rotation channels first)");
        if (!joint.is_end_site || !joint.channels.empty())
            if (Status s = check_joint_name(joint.name); !s) return s;
        if (joint.channels.size() > size_t(kMaxChannelsPerJoint))
            return engine_error("joint '" + joint.name + "' has more than 6 channels");
        for (size_t i = 0; i < joint.channels.size(); ++i)
            if (std::count(joint.channels.begin(), joint.channels.end(), joint.channels[i]) > 1)
                return engine_error("joint '" + joint.name + "' lists " + channel_name(joint.channels[i]) + " twice");
    }
    return Ok{};
}

std::string write_bvh(const Motion& motion) { return BvhWriter(motion).write(); }

Status save_bvh(const Motion& motion, const std::string& path) {
    if (Status writable = check_bvh_writable(motion); !writable)
        return make_error(path, "cannot write this motion as BVH: " + writable.error().message);
    return write_file_atomic(path, write_bvh(motion));
}

}  // namespace motex
