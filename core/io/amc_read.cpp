// AMC motions of an ASF skeleton: one frame number line, then one line per bone.
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/io/asf_amc.h"
#include "core/io/asf_amc_internal.h"
#include "core/io/text_scanner.h"

namespace motex {

namespace {

using asf_amc::is_blank_text;
using asf_amc::lower;
using asf_amc::reject_binary;

class AmcReader {
public:
    AmcReader(std::string_view text, const std::string& file, const AsfSkeleton& asf)
        : m_in(text, file), m_skeleton(asf.skeleton), m_degrees(asf.angles_in_degrees) {
        for (int j = 0; j < m_skeleton.joint_count(); ++j)
            if (!m_skeleton.joints[j].is_end_site) m_bone_joint.emplace(m_skeleton.joints[j].name, j);
        m_seen_in_frame.assign(m_skeleton.joints.size(), 0);
        for (const Joint& joint : m_skeleton.joints)
            if (!joint.channels.empty()) ++m_bones;
    }

    Status read(std::vector<double>& values, int& frame_count, std::vector<std::string>& warnings) {
        m_values = &values;
        m_warnings = &warnings;
        read_header();
        while (!m_in.at_end()) {
            TextLocation where;
            const std::string_view token = m_in.next_token(&where);
            if (token.front() == '#') {
                m_in.skip_line();
                continue;
            }
            long long number = 0;
            if (m_in.at_line_end() && parse_int(token, number) && !m_bone_joint.count(std::string(token))) {
                if (Status s = start_frame(number, where); !s) return s;
                continue;
            }
            if (Status s = read_bone_line(token, where); !s) return s;
        }
        if (m_frames == 0)
            return m_in.error("expected at least one frame (a frame number line followed by one line per bone)");
        if (m_cut.empty() && !check_frame_complete(m_in.location()))
            m_cut = std::to_string(bones_in_last_frame()) + " of " + std::to_string(m_bones) + " bones";
        if (!m_cut.empty()) {
            if (Status s = leave_out_cut_frame(); !s) return s;
        } else {
            count_gap(m_frame_gap);
        }
        warn_sequence();
        frame_count = m_frames;
        return Ok{};
    }

private:
    void read_header() {
        while (!m_in.at_end()) {
            const std::string_view token = m_in.peek_token();
            if (token.front() == '#') {
                m_in.skip_line();
                continue;
            }
            if (token.front() != ':') return;
            TextLocation where;
            const std::string k = lower(m_in.next_token(&where));
            if (k == ":degrees") {
                m_degrees = true;
            } else if (k == ":radians") {
                m_degrees = false;
            } else if (k != ":fully-specified") {
                warn(where, "unknown header keyword " + quote_token(k) + " ignored");
            }
            m_in.skip_line();
        }
    }

    void warn(TextLocation where, const std::string& message) {
        m_warnings->push_back(format_warning(m_in.file(), message, where.line, where.column));
    }

    // A frame numbered out of sequence; counted once the frame proves complete (a cut last
    // frame number is no gap).
    struct Gap {
        bool present = false;
        TextLocation where;
        long long expected = 0;
        long long found = 0;
    };

    Status start_frame(long long number, TextLocation where) {
        Gap gap;
        if (m_frames > 0) {
            if (Status s = check_frame_complete(where); !s) return s;
            count_gap(m_frame_gap);
            if (number != m_frame_number + 1) gap = Gap{true, where, m_frame_number + 1, number};
        }
        m_frame_gap = gap;
        m_frame_number = number;
        m_frame_at = where;
        ++m_frames;
        m_values->resize(m_values->size() + size_t(m_skeleton.channel_count()), 0.0);
        return Ok{};
    }

    void count_gap(const Gap& gap) {
        if (!gap.present) return;
        if (m_out_of_sequence == 0) {
            m_first_gap = gap.where;
            m_first_gap_expected = gap.expected;
            m_first_gap_found = gap.found;
        }
        ++m_out_of_sequence;
    }

    int bones_in_last_frame() const {
        int seen = 0;
        for (int j = 0; j < m_skeleton.joint_count(); ++j)
            if (!m_skeleton.joints[j].channels.empty() && m_seen_in_frame[j] == m_frames) ++seen;
        return seen;
    }

    // Only the last frame may be incomplete, because the file ends inside it (the recorder
    // stopped mid-write): the frames before it are kept, with a warning at its number line.
    Status leave_out_cut_frame() {
        --m_frames;
        m_values->resize(size_t(m_frames) * size_t(m_skeleton.channel_count()));
        if (m_frames == 0)
            return m_in.error_at(m_frame_at,
                                 "expected at least one complete frame, the only frame is cut short (" + m_cut + ")");
        m_warnings->push_back(format_warning(m_in.file(),
                                             "the last frame (" + std::to_string(m_frame_number) + ") is cut short (" +
                                                 m_cut + "); kept " + std::to_string(m_frames) + " frames",
                                             m_frame_at.line));
        return Ok{};
    }

    // True when the file ends on this line: what is wrong with it is then a cut, described by `what`.
    bool file_ends_here(const std::string& what) {
        if (!m_in.at_end()) return false;
        m_cut = what;
        return true;
    }

    // Every joint with channels needs its line; a missing one would leave a hole in the image.
    Status check_frame_complete(TextLocation where) const {
        for (int j = 0; j < m_skeleton.joint_count(); ++j) {
            const Joint& joint = m_skeleton.joints[j];
            if (joint.channels.empty() || m_seen_in_frame[j] == m_frames) continue;
            return m_in.error_at(where, "expected a line for bone " + quote_token(joint.name) + " in frame " +
                                            std::to_string(m_frame_number));
        }
        return Ok{};
    }

    Status read_bone_line(std::string_view name, TextLocation where) {
        if (m_frames == 0) return m_in.error_at(where, "expected a frame number, found " + quote_token(name));
        const auto it = m_bone_joint.find(std::string(name));
        if (it == m_bone_joint.end()) {
            if (file_ends_here("its last line is " + quote_token(name))) return Ok{};
            return m_in.error_at(where, "expected a bone of the ASF skeleton, found " + quote_token(name) +
                                            " (does the AMC belong to this ASF?)");
        }
        const int j = it->second;
        const Joint& joint = m_skeleton.joints[j];
        if (m_seen_in_frame[j] == m_frames)
            return m_in.error_at(where, "expected each bone once per frame, found " + quote_token(name) +
                                            " twice in frame " + std::to_string(m_frame_number));
        m_seen_in_frame[j] = m_frames;
        const size_t row = size_t(m_frames - 1) * size_t(m_skeleton.channel_count());
        const size_t count = joint.channels.size();
        for (size_t i = 0; i < count; ++i) {
            TextLocation at;
            const std::string_view token = m_in.next_token_on_line(&at);
            double value = 0.0;
            if (token.empty()) {
                if (file_ends_here("bone " + quote_token(name) + " has " + std::to_string(i) + " of " +
                                   std::to_string(count) + " values"))
                    return Ok{};
                return m_in.error_at(at, "expected " + std::to_string(count) + " values for bone " + quote_token(name) +
                                             ", found " + std::to_string(i));
            }
            if (!parse_double(token, value)) {
                if (could_start_a_number(token) &&
                    file_ends_here("bone " + quote_token(name) + " ends in " + quote_token(token)))
                    return Ok{};
                return m_in.error_at(
                    at, "expected a number for bone " + quote_token(name) + ", found " + quote_token(token));
            }
            if (is_rotation(joint.channels[i]) && !m_degrees) value = degrees(value);
            (*m_values)[row + size_t(joint.first_column) + i] = value;
        }
        TextLocation at;
        const std::string_view extra = m_in.next_token_on_line(&at);
        if (!extra.empty())
            return m_in.error_at(at, "expected " + std::to_string(count) + " values for bone " + quote_token(name) +
                                         ", found more: " + quote_token(extra));
        return Ok{};
    }

    void warn_sequence() {
        if (m_out_of_sequence == 0) return;
        warn(m_first_gap, "frame numbers are out of sequence at " + std::to_string(m_out_of_sequence) +
                              " place(s) (first: expected " + std::to_string(m_first_gap_expected) + ", found " +
                              std::to_string(m_first_gap_found) + "); frames are kept in file order");
    }

    TextScanner m_in;
    const Skeleton& m_skeleton;
    bool m_degrees;
    std::unordered_map<std::string, int> m_bone_joint;
    std::vector<int> m_seen_in_frame;  // the 1-based frame in which each joint last had a line
    std::vector<double>* m_values = nullptr;
    std::vector<std::string>* m_warnings = nullptr;
    int m_frames = 0;
    int m_bones = 0;  // joints with channels: each has one line per frame
    long long m_frame_number = 0;
    TextLocation m_frame_at;  // the last frame's number line
    Gap m_frame_gap;          // of the last frame, counted once it is complete
    std::string m_cut;        // how the last frame is cut short, empty while it is not
    int m_out_of_sequence = 0;
    TextLocation m_first_gap;
    long long m_first_gap_expected = 0;
    long long m_first_gap_found = 0;
};

}  // namespace

Result<Motion> parse_amc(std::string_view text, const std::string& file, const AsfSkeleton& skeleton, double fps) {
    if (!(fps > 0.0) || !std::isfinite(fps))
        return make_error(file, "expected a positive frame rate, got " + std::to_string(fps));
    if (is_blank_text(text)) return make_error(file, "expected AMC frames, the file is empty");
    if (Status s = reject_binary(text, file); !s) return s.error();
    std::vector<double> values;
    int frame_count = 0;
    Motion motion;
    motion.warnings = skeleton.warnings;
    AmcReader reader(text, file, skeleton);
    if (Status s = reader.read(values, frame_count, motion.warnings); !s) return s.error();

    motion.skeleton = skeleton.skeleton;
    motion.fps = fps;
    motion.unit = skeleton.unit;
    motion.up_axis = UpAxis::Y;
    motion.source_format = "asf/amc";
    const int channels = motion.skeleton.channel_count();
    motion.frames = Eigen::Map<const FrameImage>(values.data(), frame_count, channels);
    motion.unwrap_angles();
    if (Status valid = motion.validate(); !valid) return make_error(file, valid.error().message);
    return motion;
}

Result<Motion> load_amc(const std::string& amc_path, const std::string& asf_path, double fps) {
    Result<AsfSkeleton> skeleton = load_asf(asf_path);
    if (!skeleton) return skeleton.error();
    std::string text;
    if (Status s = read_text_file(amc_path, text); !s) return s.error();
    return parse_amc(text, amc_path, *skeleton, fps);
}

}  // namespace motex
