#include "core/gen/walk_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>
#include <span>

namespace motex {

namespace {

// ---- Proportions (cm) of a ~1.75 m person. The legs hang straight down at rest, the
// feet are flat, the arms are in a T-pose like the CMU conversions.
constexpr double kHipHalfWidth = 9.0;
constexpr double kHipDrop = 6.0;  // hip joint centres below the Hips joint
constexpr double kThigh = 43.0;
constexpr double kShin = 42.0;
constexpr double kAnkleHeight = 8.0;     // ankle joint above the ground when the foot is flat
const Vec3 kToeOffset(0.0, -6.0, 14.0);  // ankle -> ball of the foot (the ToeBase joint)
const Vec3 kToeTip(0.0, 0.0, 6.0);       // ball -> toe tip (end site)
constexpr double kBallHeight = kAnkleHeight - 6.0;

// ---- Gait timing, as fractions of a stride measured from the foot's own touchdown.
constexpr double kHeelOff = 0.25;   // foot flat until here, then it rolls on the ball
constexpr double kToeOff = 0.60;    // duty factor of a normal walk
constexpr double kLeftPhase = 0.5;  // the left foot touches down half a stride after the right

constexpr double kMaxReachFraction = 0.995;  // keeps every knee >= ~11 degrees flexed
constexpr double kMaxFrames = 200000;

const RotationOrder kOrder{{Axis::Z, Axis::Y, Axis::X}};

Quat rot(Axis axis, double deg) { return glm::angleAxis(radians(deg), axis_vector(axis)); }
Quat rot_x(double deg) { return rot(Axis::X, deg); }
Quat rot_y(double deg) { return rot(Axis::Y, deg); }
Quat rot_z(double deg) { return rot(Axis::Z, deg); }
const Quat kIdentity(1.0, 0.0, 0.0, 0.0);

// The rotation `fraction` of the way from identity to q (q^fraction).
Quat fraction_of(const Quat& q, double fraction) { return glm::slerp(kIdentity, q.w < 0.0 ? -q : q, fraction); }

double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

// Minimum-jerk ease: zero velocity and acceleration at both ends.
double min_jerk(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

double hermite(double y0, double y1, double m0, double m1, double h, double u) {
    const double u2 = u * u;
    const double u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * h * m0 + (-2 * u3 + 3 * u2) * y1 + (u3 - u2) * h * m1;
}

// A C1 curve through knots (x, y) with the given slopes dy/dx; constant outside.
struct Knot {
    double x, y, slope;
};

double through_knots(std::span<const Knot> knots, double x) {
    if (x <= knots.front().x) return knots.front().y;
    if (x >= knots.back().x) return knots.back().y;
    size_t k = 0;
    while (x > knots[k + 1].x) ++k;
    const Knot& a = knots[k];
    const Knot& b = knots[k + 1];
    const double h = b.x - a.x;
    return hermite(a.y, b.y, a.slope, b.slope, h, (x - a.x) / h);
}

// Catmull-Rom through values sampled every `spacing` starting at x0 (C1).
double catmull_rom(const std::vector<double>& v, double x0, double spacing, double x) {
    const double f = (x - x0) / spacing;
    const int n = static_cast<int>(v.size());
    const int k = std::clamp(static_cast<int>(std::floor(f)), 1, n - 3);
    const double u = f - k;
    const double m0 = 0.5 * (v[k + 1] - v[k - 1]);
    const double m1 = 0.5 * (v[k + 2] - v[k]);
    return hermite(v[k], v[k + 1], m0, m1, 1.0, u);
}

// A smooth minimum: min(a, b) rounded over a width of about k; never above min(a, b).
double soft_min(double a, double b, double k) {
    const double lo = std::min(a, b);
    return lo - k * std::log1p(std::exp(-std::abs(a - b) / k));
}

// ---- Deterministic random numbers (splitmix64; std distributions differ between
// standard libraries, and the clip must be the same everywhere).
class Rng {
public:
    explicit Rng(std::uint64_t seed) : m_state(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double normal() {
        const double u1 = std::max(uniform(), 1e-300);
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    }

private:
    std::uint64_t m_state;
};

void standardize(std::vector<double>& v) {
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    const double sd = std::sqrt(var / static_cast<double>(v.size()));
    for (double& x : v) x = std::clamp(sd > 0.0 ? (x - mean) / sd : 0.0, -3.0, 3.0);
}

// Zero-mean, unit-variance noise correlated from one stride to the next (AR(1)), so the
// variation drifts smoothly as in a real walk rather than flickering.
std::vector<double> stride_noise(int count, std::uint64_t seed, std::uint64_t stream) {
    Rng rng(seed * 0x2545F4914F6CDD1Dull + stream * 0x9E3779B97F4A7C15ull + 1);
    constexpr double kRho = 0.5;
    std::vector<double> v(static_cast<size_t>(count));
    double x = rng.normal();
    for (double& out : v) {
        out = x;
        x = kRho * x + std::sqrt(1.0 - kRho * kRho) * rng.normal();
    }
    standardize(v);
    return v;
}

// ---- Skeleton.
int add_joint(Skeleton& s, const std::string& name, int parent, Vec3 offset, bool root = false) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.rotation_order = kOrder;
    if (root) j.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
    j.channels.insert(j.channels.end(), {ChannelType::Zrotation, ChannelType::Yrotation, ChannelType::Xrotation});
    s.joints.push_back(std::move(j));
    return s.joint_count() - 1;
}

void add_end_site(Skeleton& s, int parent, Vec3 offset) {
    Joint j;
    j.name = s.joints[static_cast<size_t>(parent)].name + "_end";
    j.parent = parent;
    j.offset = offset;
    j.is_end_site = true;
    s.joints.push_back(std::move(j));
}

// side = +1 for left (+X), -1 for right.
void add_leg(Skeleton& s, int hips, double side, const char* hip, const char* prefix) {
    const std::string p = prefix;
    const int hip_joint = add_joint(s, hip, hips, Vec3(0.0));
    const int up = add_joint(s, p + "UpLeg", hip_joint, Vec3(side * kHipHalfWidth, -kHipDrop, 0.0));
    const int leg = add_joint(s, p + "Leg", up, Vec3(0.0, -kThigh, 0.0));
    const int foot = add_joint(s, p + "Foot", leg, Vec3(0.0, -kShin, 0.0));
    const int toe = add_joint(s, p + "ToeBase", foot, kToeOffset);
    add_end_site(s, toe, kToeTip);
}

void add_arm(Skeleton& s, int chest, double side, const char* prefix, const char* thumb) {
    const std::string p = prefix;
    const int shoulder = add_joint(s, p + "Shoulder", chest, Vec3(side * 2.0, 14.0, 0.0));
    const int arm = add_joint(s, p + "Arm", shoulder, Vec3(side * 15.0, 2.0, -1.0));
    const int fore = add_joint(s, p + "ForeArm", arm, Vec3(side * 29.0, 0.0, 0.0));
    const int hand = add_joint(s, p + "Hand", fore, Vec3(side * 25.0, 0.0, 0.0));
    const int finger = add_joint(s, p + "FingerBase", hand, Vec3(side * 2.0, 0.0, 0.0));
    const int index = add_joint(s, p + "HandIndex1", finger, Vec3(side * 7.0, 0.0, 0.0));
    add_end_site(s, index, Vec3(side * 5.0, 0.0, 0.0));
    const int th = add_joint(s, thumb, hand, Vec3(side * 1.0, 0.0, 2.0));
    add_end_site(s, th, Vec3(side * 3.0, 0.0, 3.0));
}

// Joint indices of walk_skeleton(), in its depth-first order.
enum J : int {
    kHips = 0,
    kLHipJoint,
    kLeftUpLeg,
    kLeftLeg,
    kLeftFoot,
    kLeftToeBase,
    kLeftToeEnd,
    kRHipJoint,
    kRightUpLeg,
    kRightLeg,
    kRightFoot,
    kRightToeBase,
    kRightToeEnd,
    kLowerBack,
    kSpine,
    kSpine1,
    kNeck,
    kNeck1,
    kHead,
    kHeadEnd,
    kLeftShoulder,
    kLeftArm,
    kLeftForeArm,
    kLeftHand,
    kLeftFingerBase,
    kLeftHandIndex1,
    kLeftIndexEnd,
    kLThumb,
    kLThumbEnd,
    kRightShoulder,
    kRightArm,
    kRightForeArm,
    kRightHand,
    kRightFingerBase,
    kRightHandIndex1,
    kRightIndexEnd,
    kRThumb,
    kRThumbEnd,
    kJointCount
};

// ---- The plan: per-stride values on an index range padded beyond [0, strides] so that
// splits and neighbours near the clip's ends exist.
constexpr int kPad = 3;

struct Plan {
    int strides = 0;
    std::vector<double> length;    // cm, index i + kPad
    std::vector<double> duration;  // s
    std::vector<double> arm_scale;
    std::vector<double> start;      // touchdown time of stride i
    std::vector<Vec3> right_ankle;  // planted ankle of the right foot at stride i's start
    std::vector<Vec3> left_ankle;   // planted ankle of the left foot half a stride later
    std::vector<double> root_z;     // pelvis forward position at half-stride phases j/2, j + 2 * kPad

    size_t at(int i) const { return static_cast<size_t>(i + kPad); }
    int first() const { return -kPad; }
    int last() const { return strides + kPad - 1; }  // last index with a length and duration
};

// Where the pelvis is along the walk at a touchdown: between the two planted feet, nearer
// the front one, so both legs reach (the rear foot is already on its toe).
constexpr double kPelvisBehindFront = 0.42;

Plan make_plan(const WalkParams& p) {
    Plan plan;
    plan.strides = p.strides;
    const int n = p.strides + 2 * kPad;
    const std::uint64_t seed = p.seed;
    const std::vector<double> nl = stride_noise(n, seed, 1);
    std::vector<double> nt = stride_noise(n, seed, 2);
    const std::vector<double> na = stride_noise(n, seed, 3);
    // A longer stride tends to take longer, as in real walks.
    for (int i = 0; i < n; ++i) nt[size_t(i)] = 0.6 * nl[size_t(i)] + 0.8 * nt[size_t(i)];
    standardize(nt);
    Rng lateral(seed * 0x5851F42D4C957F2Dull + 7);

    const double v = p.variation;
    plan.length.resize(size_t(n));
    plan.duration.resize(size_t(n));
    plan.arm_scale.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
        plan.length[size_t(i)] = p.stride_length_m * 100.0 * (1.0 + v * nl[size_t(i)]);
        plan.duration[size_t(i)] = p.stride_duration_s * (1.0 + v * nt[size_t(i)]);
        plan.arm_scale[size_t(i)] = 1.0 + v * na[size_t(i)];
    }

    // Stride starts and right footsteps: index 0 at t = 0, z = 0; one more than strides.
    plan.start.assign(size_t(n + 1), 0.0);
    std::vector<double> zr(size_t(n + 1), 0.0);
    for (int i = 1; i <= p.strides + kPad; ++i) {
        plan.start[plan.at(i)] = plan.start[plan.at(i - 1)] + plan.duration[plan.at(i - 1)];
        zr[plan.at(i)] = zr[plan.at(i - 1)] + plan.length[plan.at(i - 1)];
    }
    for (int i = -1; i >= -kPad; --i) {
        plan.start[plan.at(i)] = plan.start[plan.at(i + 1)] - plan.duration[plan.at(i)];
        zr[plan.at(i)] = zr[plan.at(i + 1)] - plan.length[plan.at(i)];
    }
    const double half_width = 0.5 * p.step_width_cm;
    plan.right_ankle.resize(size_t(n + 1));
    plan.left_ankle.resize(size_t(n + 1));
    for (int i = -kPad; i <= p.strides + kPad; ++i) {
        const size_t k = plan.at(i);
        const double left_z = i < p.strides + kPad ? zr[k] + 0.5 * plan.length[k] : zr[k] + 0.5 * plan.length[k - 1];
        // Real footsteps wander a few millimetres sideways.
        plan.right_ankle[k] = Vec3(-half_width + 0.3 * lateral.normal(), kAnkleHeight, zr[k]);
        plan.left_ankle[k] = Vec3(half_width + 0.3 * lateral.normal(), kAnkleHeight, left_z);
    }

    // Pelvis forward position at every touchdown (j even: right, j odd: left).
    for (int j = -2 * kPad + 2; j <= 2 * (p.strides + kPad) - 2; ++j) {
        const int i = j >= 0 ? j / 2 : -((-j + 1) / 2);
        double front, back;
        if (j - 2 * i == 0) {
            front = plan.right_ankle[plan.at(i)].z;
            back = plan.left_ankle[plan.at(i - 1)].z;
        } else {
            front = plan.left_ankle[plan.at(i)].z;
            back = plan.right_ankle[plan.at(i)].z;
        }
        plan.root_z.push_back(front - kPelvisBehindFront * (front - back));
    }
    return plan;
}

constexpr double kRootKnotStart = -kPad + 1.0;  // phase of plan.root_z[0]

// Stride phase as a C1 function of time: phase i at stride i's touchdown, slopes the
// neighbouring strides' mean rate, so periodic motions change pace without a kink.
double phase_at(const Plan& plan, double t) {
    const auto begin = plan.start.begin() + 1;
    const auto end = plan.start.end() - 1;
    const auto it = std::upper_bound(begin, end, t);
    const int k = static_cast<int>(it - plan.start.begin()) - 1;  // plan.start[k] <= t
    const int i = k - kPad;
    const double t0 = plan.start[size_t(k)];
    const double h = plan.start[size_t(k + 1)] - t0;
    auto rate = [&](int knot) {
        const int lo = std::max(knot - 1, 0);
        const int hi = std::min(knot, static_cast<int>(plan.duration.size()) - 1);
        return 2.0 / (plan.duration[size_t(lo)] + plan.duration[size_t(hi)]);
    };
    return hermite(i, i + 1, rate(k), rate(k + 1), h, (t - t0) / h);
}

// ---- Feet. A foot's pose is its ball (ToeBase joint) position, its pitch (heel up
// positive, degrees), the toe segment's pitch against the ground, and a fixed toe-out yaw.
struct FootPose {
    Vec3 ball{0.0};
    double pitch = 0.0;
    double toe_pitch = 0.0;
    double yaw = 0.0;
};

constexpr double kToeOffPitch = 55.0;  // heel-up angle at toe-off
constexpr double kSwingPeakPitch = 63.0;
constexpr double kLateSwingPitch = -6.0;  // toe up before landing
constexpr double kToeOutDeg = 6.0;
// Swing shares: the ball starts forward after lifting and arrives before setting down,
// so while it is near the ground it moves only vertically.
constexpr double kSwingForwardStart = 0.04;
constexpr double kSwingForwardEnd = 0.93;

Quat foot_rotation(const FootPose& f) { return rot_y(f.yaw) * rot_x(f.pitch); }
Quat toe_rotation(const FootPose& f) { return rot_y(f.yaw) * rot_x(f.toe_pitch); }
Vec3 ankle_of(const FootPose& f) { return f.ball - foot_rotation(f) * kToeOffset; }

Vec3 ball_of_footstep(const Vec3& ankle, double yaw) { return ankle + rot_y(yaw) * kToeOffset; }

double swing_pitch(double s) {
    constexpr double kRoll = kToeOff - kHeelOff;
    // Continue the roll's rate (pitch = kToeOffPitch * u^2 over the roll) into the swing.
    const double start_slope = 2.0 * kToeOffPitch / kRoll * (1.0 - kToeOff);
    const std::array<Knot, 4> knots{{{0.0, kToeOffPitch, start_slope},
                                     {0.15, kSwingPeakPitch, 0.0},
                                     {0.72, kLateSwingPitch, 0.0},
                                     {0.95, 0.0, 0.0}}};
    return through_knots(knots, s);
}

// Lift of the ball above its planted height during the swing (cm); clears the toe tip
// early in the swing and the heel late, when the foot is toe up.
double swing_lift(double s) {
    const std::array<Knot, 7> knots{{{0.0, 0.0, 0.0},
                                     {0.12, 2.5, 25.0},
                                     {0.30, 5.0, 0.0},
                                     {0.60, 3.4, -4.0},
                                     {0.80, 2.4, -8.0},
                                     {0.93, 0.8, -10.0},
                                     {1.0, 0.0, 0.0}}};
    return through_knots(knots, s);
}

// `local` is the stride phase relative to this foot's touchdowns; `footsteps` its planted ankles.
FootPose plan_foot(const Plan& plan, const std::vector<Vec3>& footsteps, double local, double yaw) {
    const int k = static_cast<int>(std::floor(local));
    const double f = local - k;
    FootPose pose;
    pose.yaw = yaw;
    const Vec3 here = ball_of_footstep(footsteps[plan.at(k)], yaw);
    if (f < kToeOff) {
        pose.ball = here;
        const double u = std::clamp((f - kHeelOff) / (kToeOff - kHeelOff), 0.0, 1.0);
        // Rolls on the ball, which stays put; the heel rises gently (u^3) and leaves with
        // the rate the swing continues (twice the mean rate).
        pose.pitch = kToeOffPitch * u * u * u * (2.0 - u);
        return pose;
    }
    const Vec3 next = ball_of_footstep(footsteps[plan.at(k + 1)], yaw);
    const double s = (f - kToeOff) / (1.0 - kToeOff);
    const double forward = min_jerk((s - kSwingForwardStart) / (kSwingForwardEnd - kSwingForwardStart));
    pose.ball = here + (next - here) * forward;
    pose.ball.y = kBallHeight + swing_lift(s);
    pose.pitch = swing_pitch(s);
    // The toe peels off the ground flat, then follows the foot.
    pose.toe_pitch = pose.pitch * smoothstep(s / 0.35);
    return pose;
}

// ---- Legs: analytic two-bone IK. World rotations of thigh and shin that put the ankle at
// `ankle` from the hip at `hip`, the knee bending towards `pole`.
struct LegSolution {
    Quat thigh;
    double knee_deg = 0.0;
};

LegSolution solve_leg(const Vec3& hip, const Vec3& ankle, const Vec3& pole) {
    const Vec3 to_ankle = ankle - hip;
    const double reach = glm::length(to_ankle);
    const Vec3 u = to_ankle / reach;
    const double d = std::clamp(reach, std::abs(kThigh - kShin) + 1e-6, kThigh + kShin - 1e-9);
    const double cos_hip = std::clamp((kThigh * kThigh + d * d - kShin * kShin) / (2 * kThigh * d), -1.0, 1.0);
    const double sin_hip = std::sqrt(1.0 - cos_hip * cos_hip);
    const double cos_knee_inner =
        std::clamp((kThigh * kThigh + kShin * kShin - d * d) / (2 * kThigh * kShin), -1.0, 1.0);
    const Vec3 side = glm::normalize(pole - glm::dot(pole, u) * u);
    const Vec3 thigh_dir = cos_hip * u + sin_hip * side;
    // Thigh frame: X = knee hinge, Y = up the bone (bones point down -Y at rest), Z = X x Y.
    const Vec3 x = glm::normalize(glm::cross(side, u));
    const Vec3 y = -thigh_dir;
    const Vec3 z = glm::cross(x, y);
    LegSolution out;
    out.thigh = glm::quat_cast(glm::dmat3(x, y, z));
    out.knee_deg = 180.0 - degrees(std::acos(cos_knee_inner));  // flexion about +X, shin goes back
    return out;
}

// ---- One frame of the walk as local joint rotations and the root position.
struct BodyPose {
    Vec3 root{0.0};
    std::array<Quat, kJointCount> local;
    BodyPose() { local.fill(kIdentity); }
};

constexpr double kPelvisHeight = 98.0;
constexpr double kReachSoftness = 2.0;  // before the reach limit lowers it near double support
constexpr double kPelvisBob = 1.2;
constexpr double kPelvisSway = 2.5;
constexpr double kPelvisYaw = 5.0;
constexpr double kPelvisList = 3.5;
constexpr double kPelvisTilt = 1.5;
constexpr double kThoraxYaw = 4.0;  // counter to the pelvis
constexpr double kTrunkLean = 4.0;
constexpr double kArmMean = -3.0;
constexpr double kArmLag = 0.05;
constexpr double kArmAbduction = 8.0;

Quat pelvis_rotation(double phase) {
    const double w = 2.0 * kPi * phase;
    const double yaw = kPelvisYaw * std::cos(w);           // right hip forward at right touchdown
    const double list = -kPelvisList * std::sin(w - 0.3);  // the swing side drops
    const double tilt = kPelvisTilt * std::cos(2.0 * w - 0.6);
    return rot_y(yaw) * rot_x(tilt) * rot_z(list);
}

// Pelvis height: a bob that peaks at mid-stance, lowered where a leg would not reach its
// planned ankle (near double support), smoothly so the knees never snap straight.
double pelvis_height(double phase, const Quat& pelvis, const Vec3& root_xz, const Vec3& left_ankle,
                     const Vec3& right_ankle) {
    double y = kPelvisHeight - kPelvisBob * std::cos(4.0 * kPi * (phase - 0.08));
    const double max_reach = kMaxReachFraction * (kThigh + kShin);
    for (int side = 0; side < 2; ++side) {
        const Vec3 offset = pelvis * Vec3(side == 0 ? kHipHalfWidth : -kHipHalfWidth, -kHipDrop, 0.0);
        const Vec3& ankle = side == 0 ? left_ankle : right_ankle;
        const double dx = root_xz.x + offset.x - ankle.x;
        const double dz = root_xz.z + offset.z - ankle.z;
        const double vertical = std::sqrt(std::max(max_reach * max_reach - dx * dx - dz * dz, 1.0));
        y = soft_min(y, ankle.y - offset.y + vertical, kReachSoftness);
    }
    return y;
}

struct LegJoints {
    int up, leg, foot, toe;
};

void pose_leg(BodyPose& body, const Quat& pelvis, const FootPose& foot, double side, const LegJoints& j) {
    const Vec3 hip = body.root + pelvis * Vec3(side * kHipHalfWidth, -kHipDrop, 0.0);
    const Quat foot_world = foot_rotation(foot);
    const Vec3 pole = rot_y(0.5 * foot.yaw) * (pelvis * Vec3(0.0, 0.0, 1.0));
    const LegSolution leg = solve_leg(hip, ankle_of(foot), pole);
    const Quat shin = leg.thigh * rot_x(leg.knee_deg);
    body.local[size_t(j.up)] = glm::conjugate(pelvis) * leg.thigh;  // the HipJoint stays identity
    body.local[size_t(j.leg)] = rot_x(leg.knee_deg);
    body.local[size_t(j.foot)] = glm::conjugate(shin) * foot_world;
    body.local[size_t(j.toe)] = glm::conjugate(foot_world) * toe_rotation(foot);
}

void pose_upper_body(BodyPose& body, const Quat& pelvis, double phase, double arm_scale, double arm_swing_deg) {
    const double w = 2.0 * kPi * phase;
    const Quat thorax = rot_y(-kThoraxYaw * std::cos(w)) * rot_x(kTrunkLean + 1.0 * std::cos(2.0 * w - 1.0)) *
                        rot_z(0.3 * kPelvisList * std::sin(w - 0.3));
    const Quat spine = fraction_of(glm::conjugate(pelvis) * thorax, 1.0 / 3.0);
    body.local[kLowerBack] = body.local[kSpine] = body.local[kSpine1] = spine;
    // The head stays level and looks ahead.
    const Quat head = rot_x(-1.0);
    const Quat neck = fraction_of(glm::conjugate(thorax) * head, 1.0 / 3.0);
    body.local[kNeck] = body.local[kNeck1] = body.local[kHead] = neck;

    // Arms swing against the legs: the left arm is forward when the right foot lands.
    const double amplitude = arm_swing_deg * arm_scale;
    const double left_swing = kArmMean + amplitude * std::cos(w - 2.0 * kPi * kArmLag);
    const double right_swing = kArmMean - amplitude * std::cos(w - 2.0 * kPi * kArmLag);
    const double swing_unit = arm_swing_deg > 0.0 ? 1.0 / arm_swing_deg : 0.0;
    const double left_elbow = 18.0 + 0.6 * (left_swing - kArmMean + amplitude);
    const double right_elbow = 18.0 + 0.6 * (right_swing - kArmMean + amplitude);
    body.local[kLeftShoulder] = rot_y(-2.0 * (left_swing - kArmMean) * swing_unit);
    body.local[kRightShoulder] = rot_y(2.0 * (right_swing - kArmMean) * swing_unit);
    body.local[kLeftArm] = rot_x(-left_swing) * rot_z(-(90.0 - kArmAbduction));
    body.local[kRightArm] = rot_x(-right_swing) * rot_z(90.0 - kArmAbduction);
    body.local[kLeftForeArm] = rot_y(-left_elbow);
    body.local[kRightForeArm] = rot_y(right_elbow);
    body.local[kLeftHand] = rot_y(-6.0) * rot_z(-4.0);
    body.local[kRightHand] = rot_y(6.0) * rot_z(4.0);
    body.local[kLeftFingerBase] = rot_z(-10.0);
    body.local[kRightFingerBase] = rot_z(10.0);
    body.local[kLeftHandIndex1] = rot_z(-15.0);
    body.local[kRightHandIndex1] = rot_z(15.0);
    body.local[kLThumb] = rot_y(-10.0);
    body.local[kRThumb] = rot_y(10.0);
}

BodyPose pose_at(const Plan& plan, const WalkParams& params, double t) {
    const double phase = phase_at(plan, t);
    const FootPose left = plan_foot(plan, plan.left_ankle, phase - kLeftPhase, kToeOutDeg);
    const FootPose right = plan_foot(plan, plan.right_ankle, phase, -kToeOutDeg);
    const Quat pelvis = pelvis_rotation(phase);

    BodyPose body;
    body.root.x = -kPelvisSway * std::sin(2.0 * kPi * phase) +
                  0.5 * (plan.left_ankle[plan.at(0)].x + plan.right_ankle[plan.at(0)].x);
    body.root.z = catmull_rom(plan.root_z, kRootKnotStart, 0.5, phase);
    body.root.y = pelvis_height(phase, pelvis, body.root, ankle_of(left), ankle_of(right));
    body.local[kHips] = pelvis;
    pose_leg(body, pelvis, left, 1.0, {kLeftUpLeg, kLeftLeg, kLeftFoot, kLeftToeBase});
    pose_leg(body, pelvis, right, -1.0, {kRightUpLeg, kRightLeg, kRightFoot, kRightToeBase});
    const double arm_scale = catmull_rom(plan.arm_scale, -kPad + 0.5, 1.0, phase);
    pose_upper_body(body, pelvis, phase, arm_scale, params.arm_swing_deg);
    return body;
}

int frame_count_of(const Plan& plan, double fps) {
    const double total = plan.start[plan.at(plan.strides)];
    return static_cast<int>(std::floor(total * fps + 1e-9)) + 1;
}

// Writes one frame's channels, each joint's Euler angles nearest the previous frame's.
void write_frame(const Skeleton& skeleton, const BodyPose& body, std::span<double> row, std::span<Vec3> previous) {
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const Joint& joint = skeleton.joints[size_t(j)];
        if (joint.is_end_site) continue;
        const Vec3 angles = quat_to_euler(joint.rotation_order, body.local[size_t(j)], previous[size_t(j)]);
        previous[size_t(j)] = angles;
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const ChannelType type = joint.channels[c];
            const int axis = static_cast<int>(channel_axis(type));
            double value = 0.0;
            if (is_position(type)) {
                value = body.root[axis];
            } else {
                for (int k = 0; k < 3; ++k)
                    if (joint.rotation_order.axes[size_t(k)] == channel_axis(type)) value = angles[k];
            }
            row[size_t(joint.first_column) + c] = value;
        }
    }
}

Status check_range(const char* name, double value, double lo, double hi) {
    if (std::isfinite(value) && value >= lo && value <= hi) return Ok{};
    char text[160];
    std::snprintf(text, sizeof text, "expected %s in [%g, %g], got %g", name, lo, hi, value);
    return engine_error(text);
}

}  // namespace

Status check_walk_params(const WalkParams& p) {
    const Status checks[] = {
        check_range("strides", p.strides, 1, 2000),
        check_range("fps", p.fps, 10, 1000),
        check_range("stride_length_m", p.stride_length_m, 0.5, 1.6),
        check_range("stride_duration_s", p.stride_duration_s, 0.8, 2.5),
        check_range("variation", p.variation, 0.0, 0.15),
        check_range("arm_swing_deg", p.arm_swing_deg, 0.0, 60.0),
        check_range("step_width_cm", p.step_width_cm, 0.0, 40.0),
    };
    for (const Status& check : checks)
        if (!check) return check;
    // The longest clip the variation allows (durations are clamped at 3 sigma).
    const double frames = p.strides * p.stride_duration_s * (1.0 + 3.0 * p.variation) * p.fps;
    if (frames > kMaxFrames) return engine_error("expected at most 200000 frames (strides x stride_duration_s x fps)");
    return Ok{};
}

Skeleton walk_skeleton() {
    Skeleton s;
    const int hips = add_joint(s, "Hips", -1, Vec3(0.0), true);
    add_leg(s, hips, 1.0, "LHipJoint", "Left");
    add_leg(s, hips, -1.0, "RHipJoint", "Right");
    const int lower_back = add_joint(s, "LowerBack", hips, Vec3(0.0));
    const int spine = add_joint(s, "Spine", lower_back, Vec3(0.0, 10.0, -1.0));
    const int chest = add_joint(s, "Spine1", spine, Vec3(0.0, 18.0, 0.0));
    const int neck = add_joint(s, "Neck", chest, Vec3(0.0, 17.0, 0.0));
    const int neck1 = add_joint(s, "Neck1", neck, Vec3(0.0, 6.0, 1.0));
    const int head = add_joint(s, "Head", neck1, Vec3(0.0, 6.0, 0.0));
    add_end_site(s, head, Vec3(0.0, 19.0, 0.0));
    add_arm(s, chest, 1.0, "Left", "LThumb");
    add_arm(s, chest, -1.0, "Right", "RThumb");
    s.assign_columns();
    return s;
}

WalkPlan plan_walk(const WalkParams& params) {
    WalkPlan out;
    if (!check_walk_params(params)) return out;
    const Plan plan = make_plan(params);
    for (int i = 0; i <= params.strides; ++i) {
        out.stride_start_s.push_back(plan.start[plan.at(i)]);
        out.right_footsteps.push_back(plan.right_ankle[plan.at(i)]);
        out.left_footsteps.push_back(plan.left_ankle[plan.at(i - 1)]);
    }
    for (int i = 0; i < params.strides; ++i) {
        out.stride_duration_s.push_back(plan.duration[plan.at(i)]);
        out.stride_length_cm.push_back(plan.length[plan.at(i)]);
        out.arm_swing_scale.push_back(plan.arm_scale[plan.at(i)]);
    }
    out.frame_count = frame_count_of(plan, params.fps);
    return out;
}

Motion generate_walk(const WalkParams& params) {
    Motion motion;
    motion.skeleton = walk_skeleton();
    motion.fps = params.fps > 0.0 ? params.fps : 120.0;
    motion.unit = LengthUnit::centimetres();
    motion.up_axis = UpAxis::Y;
    motion.source_format = "generated";
    if (Status valid = check_walk_params(params); !valid) {
        motion.frames.resize(0, motion.skeleton.channel_count());
        motion.warnings.push_back(valid.error().message);
        return motion;
    }
    const Plan plan = make_plan(params);
    const int frames = frame_count_of(plan, params.fps);
    motion.frames.resize(frames, motion.skeleton.channel_count());
    std::vector<Vec3> previous(size_t(motion.skeleton.joint_count()), Vec3(0.0));
    for (int f = 0; f < frames; ++f) {
        const BodyPose body = pose_at(plan, params, f / params.fps);
        const std::span<double> row(motion.frames.data() + Eigen::Index(f) * motion.frames.cols(),
                                    size_t(motion.frames.cols()));
        write_frame(motion.skeleton, body, row, previous);
    }
    return motion;
}

}  // namespace motex
