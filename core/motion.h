#pragma once
// Motion: a skeleton, a frame rate and the frame image (DESIGN.md "Data model";
// the paper's Fig. 1): one row per frame, one column per degree of freedom.
#include <string>
#include <vector>

#include "core/eigen.h"
#include "core/skeleton.h"

namespace motex {

// Row-major so that one frame is contiguous: FK, file I/O and the renderer read frames.
using FrameImage = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

enum class UpAxis : unsigned char { Y, Z };

// The length unit of a motion's offsets and positions.
struct LengthUnit {
    std::string name = "unknown";  // "m", "cm", "mm", "in", "cmu" (ASF length 0.45), ...
    double metres_per_unit = 1.0;
    bool detected = false;  // true when guessed from the skeleton's size, not stated by the file

    static LengthUnit metres() { return {"m", 1.0, false}; }
    static LengthUnit centimetres() { return {"cm", 0.01, false}; }
    static LengthUnit inches() { return {"in", 0.0254, false}; }
    // CMU ASF ":units length 0.45": a file unit is 1/0.45 inches (5.644 cm).
    static LengthUnit asf(double length_scale);
};

// Which joint and which degree of freedom a column holds.
struct ColumnInfo {
    int joint = 0;
    ChannelType channel = ChannelType::Xrotation;
};

struct Motion {
    Skeleton skeleton;
    double fps = 120.0;
    FrameImage frames;  // frames x channels; rotations in degrees, unwrapped along time
    LengthUnit unit;
    UpAxis up_axis = UpAxis::Y;
    std::string source_format;          // "bvh", "asf/amc", "gltf", "generated", ...
    std::vector<std::string> warnings;  // non-fatal findings of the importer

    int frame_count() const { return static_cast<int>(frames.rows()); }
    int channel_count() const { return static_cast<int>(frames.cols()); }
    double frame_time() const { return 1.0 / fps; }
    double duration() const { return frame_count() > 0 ? (frame_count() - 1) / fps : 0.0; }

    ColumnInfo column(int c) const;
    std::vector<ColumnInfo> columns() const;
    // "Hips.Zrotation"
    std::string column_name(int c) const;
    int column_of(int joint, ChannelType channel) const;  // -1 if the joint lacks it

    // Shifts every rotation column by multiples of 360 so no frame-to-frame step exceeds
    // 180 degrees. Importers call it; distances, averages and PCA need it.
    void unwrap_angles();
    // Ok when frames, skeleton and columns agree and every value is finite.
    Status validate() const;
};

// Guesses the unit from the rest-pose height of a standing skeleton, picking among
// metres, centimetres, inches and CMU ASF units the one whose height is most human.
LengthUnit detect_unit(const Skeleton& skeleton, UpAxis up);
// The same from the posed character (the tallest of up to 16 frames), which is right also
// where the rest pose is not a standing pose (Bandai's bones all point along X at rest).
// Falls back to the rest pose when the motion has no frames.
LengthUnit detect_unit(const Motion& motion);

// Y-up unless the rest pose clearly extends along Z.
UpAxis detect_up_axis(const Skeleton& skeleton);
// The same from the posed character (frames spread over the clip).
UpAxis detect_up_axis(const Motion& motion);

}  // namespace motex
