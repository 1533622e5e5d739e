#pragma once
// The rigid hybrid model of planar MARLO used for gait design (docs/rigid-model.md).
//
// Built from a RobotDescription (i.e. from models/marlo/marlo.urdf): every mass,
// length and inertia comes from the description; nothing is typed twice.
//
// Coordinates (the paper's, Da, Hartley, Grizzle 2017, Sec. II-B), in this order:
//
//   q = (theta, qLA_stance, qLA_swing, qKA_stance, qKA_swing)
//        [0]     [1]         [2]        [3]         [4]
//
//   theta: torso pitch about +y (world), positive leans the torso forward.
//   qLA = (qA + qB) / 2, qKA = qB - qA per leg, with qA, qB the angles of leg
//   motors A and B relative to the torso about +y, zero with the link hanging
//   straight down, positive swinging the foot backward.
//
// The first leg of q is the stance leg. Which physical leg that is, is the
// model's `stance_side()` (right by default): with stance_side() == kRight, q is
// exactly the paper's (theta, qLA_right, qLA_left, qKA_right, qKA_left). After an
// impact the roles swap (Impact() relabels), so a gait's odd steps are the other
// side's; for MARLO's mirror-symmetric legs both sides have the same model
// (sagittal_asymmetry() says how far that holds). The Bezier coefficients alpha
// (5 sets x 6) are one set per element of q, in q's order; the tracker and the
// policies share this order.
//
// Motor torques u (motor side, N m, before the gear ratio N):
//   u = (stance A, stance B, swing A, swing B)
//        [0]       [1]       [2]      [3]
// A motor torque u_m acts between the torso and its link as the joint torque
// N * u_m on the motor angle q_m (the generalized force N u_m on q_m).
//
// Sagittal points are (x forward, z up) in metres. In single support the
// stance foot point is the origin. The foot point is the centre of the lower
// leg's contact sphere; the sphere's radius only shifts every foot point by the
// same height above its ground (rolling of the sphere is neglected: a point foot).
//
// Extended (floating) coordinates, used for the impact and ground forces:
//   q_e = (x, z, q), (x, z) = the torso link frame's origin (the hip axis) in the
//   sagittal plane of the world.
//
// Not modelled: the series leaf springs (the paper neglects them), joint
// friction and damping, hip abduction (locked at zero), lateral motion.
//
// Hot-path functions use fixed-size Eigen types and do not allocate; they do
// not validate their arguments (NaN in, NaN out): the constructor does the checking.
//
// Changes since the first published version of this header: ImpactResult gained
// extended_velocity (an added field; no signature changed).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "plants/model/robot_description.h"

namespace marlo::plants {

// Indices into q and dq (the order alpha and the tracker share).
namespace planar_index {
inline constexpr int kTorsoPitch = 0;
inline constexpr int kStanceLegAngle = 1;
inline constexpr int kSwingLegAngle = 2;
inline constexpr int kStanceKneeAngle = 3;
inline constexpr int kSwingKneeAngle = 4;
inline constexpr int kSize = 5;
}  // namespace planar_index

// Indices into the motor torque vector u.
namespace planar_motor {
inline constexpr int kStanceA = 0;
inline constexpr int kStanceB = 1;
inline constexpr int kSwingA = 2;
inline constexpr int kSwingB = 3;
inline constexpr int kSize = 4;
}  // namespace planar_motor

// Indices into the extended coordinates q_e = (x, z, q).
namespace extended_index {
inline constexpr int kBaseX = 0;
inline constexpr int kBaseZ = 1;
inline constexpr int kFirstJoint = 2;  // q_e[kFirstJoint + i] = q[i]
inline constexpr int kSize = 7;
}  // namespace extended_index

using PlanarVector = Eigen::Matrix<double, 5, 1>;
using PlanarMatrix = Eigen::Matrix<double, 5, 5>;
using PlanarInputMatrix = Eigen::Matrix<double, 5, 4>;
using PlanarJacobian = Eigen::Matrix<double, 2, 5>;
using MotorVector = Eigen::Matrix<double, 4, 1>;
using ExtendedVector = Eigen::Matrix<double, 7, 1>;
using ExtendedMatrix = Eigen::Matrix<double, 7, 7>;
using ExtendedInputMatrix = Eigen::Matrix<double, 7, 4>;
using ExtendedJacobian = Eigen::Matrix<double, 2, 7>;

enum class StanceSide { kRight, kLeft };
// Which foot of the extended model a foot function means.
enum class FootRole { kStance, kSwing };

struct PlanarRigidModelOptions {
  // Which physical leg the first leg of q is.
  StanceSide stance_side = StanceSide::kRight;
  // Spins each leg rotor (J_m = the actuator's rotor_inertia, N its gear ratio)
  // at theta_dot + N qdot_m: kinetic energy 1/2 J_m (theta_dot + N qdot_m)^2.
  // The hip links' URDF mass properties include their motors, so the rotors'
  // axial inertia is taken out of the torso body (where the hips are lumped)
  // instead of being counted twice, as the Simbody plant does. Off: the rotors
  // are locked to their housings (the URDF's rigid mass properties alone).
  bool include_rotor_inertia = true;
  double gravity = 9.81;  // m/s^2, along -z
};

// Single support (stance foot pinned): M(q) ddq + bias(q, dq) = B u.
struct SingleSupportDynamics {
  PlanarMatrix mass;     // M(q), symmetric positive definite
  PlanarVector bias;     // C(q, dq) dq + G(q)
  PlanarVector gravity;  // G(q) = dV/dq
};

struct SingleSupportSolution {
  PlanarVector ddq;
  // Ground reaction force on the robot at the stance foot, (x tangential,
  // z normal), N. Friction cone: |f.x()| <= mu f.z().
  Eigen::Vector2d ground_force;
};

// Floating model: M_e(q_e) ddq_e + bias_e(q_e, dq_e) = B_e u + J^T F.
// M_e, bias_e and B_e do not depend on (x, z); only q_e's last five matter.
struct ExtendedDynamics {
  ExtendedMatrix mass;
  ExtendedVector bias;
  ExtendedVector gravity;
};

// Delta(q-, dq-) -> (q+, dq+, impulse): rigid plastic impact of the swing foot
// (Westervelt et al. 2007, Sec. 3.4), then relabelling.
struct ImpactResult {
  PlanarVector q;   // relabelled: the former swing leg is the new stance leg
  PlanarVector dq;  // relabelled post-impact velocity (new stance foot at rest)
  // Impulse of the ground on the robot at the new stance foot, (x, z), N s.
  // The Table I bound (15 N s) is meant for impulse.norm().
  Eigen::Vector2d impulse;
  // Post-impact velocity of the old stance foot (x, z), m/s: a valid
  // touchdown lifts it off (z >= 0) rather than pulling it into the ground.
  Eigen::Vector2d lift_off_velocity;
  // The post-impact velocity in the extended coordinates, before relabelling
  // (q_e built by ToExtended with the old stance foot at the origin).
  ExtendedVector extended_velocity;
};

// One rigid body of the planar model (a URDF link, or several rigidly joined).
struct PlanarBody {
  std::string name;                // the link's name (torso: the root link's name)
  std::vector<std::string> links;  // every URDF link lumped into this body
  double mass = 0;
  double inertia_yy = 0;  // about the centre of mass, kg m^2
};

struct PlanarBodyPose {
  Eigen::Vector2d com;  // sagittal position of the centre of mass
  Eigen::Vector2d com_velocity;
  double pitch = 0;  // absolute angle of the body about +y
  double pitch_rate = 0;
};

class PlanarRigidModel {
 public:
  // Reads the torso (root link), per leg the two sagittal motor joints and
  // their actuators, the two passive parallelogram joints, the loop closure and
  // the foot contact sphere. Throws std::invalid_argument naming the file and
  // element when the description is not a MARLO-like parallelogram biped
  // (missing actuator or contact, a loop that does not close in the
  // parallelogram's closed form, a non-sagittal leg axis, NaN or negative mass).
  explicit PlanarRigidModel(const RobotDescription& description,
                            const PlanarRigidModelOptions& options = {});

  // --- Parameters (all from the description) -------------------------------
  StanceSide stance_side() const { return options_.stance_side; }
  const PlanarRigidModelOptions& options() const { return options_; }
  double total_mass() const { return total_mass_; }
  double gravity() const { return options_.gravity; }
  double gear_ratio() const { return gear_ratio_; }                  // N
  double rotor_inertia() const { return rotor_inertia_; }            // J_m at the motor
  double motor_torque_limit() const { return motor_torque_limit_; }  // N m, motor side
  double foot_radius() const { return foot_radius_; }
  // Largest difference between the right and left legs' sagittal parameters
  // (mass-weighted lever vectors in kg m, inertias in kg m^2); 0 for mirrored legs.
  double sagittal_asymmetry() const { return sagittal_asymmetry_; }
  // Bodies in a fixed order: torso, then stance leg A, four-bar, B, lower leg,
  // then the swing leg's in the same order.
  const std::vector<PlanarBody>& bodies() const { return bodies_; }

  // --- Coordinate maps -----------------------------------------------------
  // Motor angles (stance A, stance B, swing A, swing B) relative to the torso.
  static MotorVector MotorAngles(const PlanarVector& q);
  static PlanarVector FromMotorAngles(double torso_pitch, const MotorVector& motor_angles);
  // Swaps the stance and swing legs' entries; an involution.
  static PlanarVector Relabel(const PlanarVector& q);

  // --- Single-support kinematics (stance foot point at the origin) ---------
  Eigen::Vector2d HipPosition(const PlanarVector& q) const;  // torso origin (hip axis)
  Eigen::Vector2d HipVelocity(const PlanarVector& q, const PlanarVector& dq) const;
  Eigen::Vector2d SwingFootPosition(const PlanarVector& q) const;
  Eigen::Vector2d SwingFootVelocity(const PlanarVector& q, const PlanarVector& dq) const;
  PlanarJacobian SwingFootJacobian(const PlanarVector& q) const;
  Eigen::Vector2d CenterOfMass(const PlanarVector& q) const;
  Eigen::Vector2d CenterOfMassVelocity(const PlanarVector& q, const PlanarVector& dq) const;

  // --- Single-support dynamics ---------------------------------------------
  SingleSupportDynamics SingleSupport(const PlanarVector& q, const PlanarVector& dq) const;
  // B: constant, maps motor torques u to generalized forces on q.
  const PlanarInputMatrix& InputMatrix() const { return input_matrix_; }
  // ddq = M^-1 (B u - bias).
  PlanarVector Acceleration(const PlanarVector& q, const PlanarVector& dq,
                            const MotorVector& u) const;
  // ddq and the stance foot's ground reaction force (from the centre of mass's
  // acceleration: F = m (a_com - g)); exact, and cheaper than the extended form.
  SingleSupportSolution SolveSingleSupport(const PlanarVector& q, const PlanarVector& dq,
                                           const MotorVector& u) const;
  // The stance foot's ground reaction force for a known acceleration ddq,
  // F = m (a_com - g): what SolveSingleSupport returns for the ddq it solves,
  // without the mass matrix (the HZD knows ddq already).
  Eigen::Vector2d GroundForce(const PlanarVector& q, const PlanarVector& dq,
                              const PlanarVector& ddq) const;
  // The same force from the extended model with the foot constraint,
  // F = -(J M_e^-1 J^T)^-1 (J M_e^-1 (B_e u - bias_e) + Jdot dq_e): a cross-check.
  Eigen::Vector2d GroundForceFromExtendedModel(const PlanarVector& q, const PlanarVector& dq,
                                               const MotorVector& u) const;
  // Energies (potential zero at the stance foot point's height); with u = 0 their
  // sum is conserved.
  double KineticEnergy(const PlanarVector& q, const PlanarVector& dq) const;
  double PotentialEnergy(const PlanarVector& q) const;

  // --- Extended (floating) model -------------------------------------------
  ExtendedDynamics Extended(const ExtendedVector& qe, const ExtendedVector& dqe) const;
  const ExtendedInputMatrix& ExtendedInput() const { return extended_input_matrix_; }
  // Free flight (no contact): ddq_e = M_e^-1 (B_e u - bias_e).
  ExtendedVector ExtendedAcceleration(const ExtendedVector& qe, const ExtendedVector& dqe,
                                      const MotorVector& u) const;
  Eigen::Vector2d FootPosition(const ExtendedVector& qe, FootRole foot) const;
  Eigen::Vector2d FootVelocity(const ExtendedVector& qe, const ExtendedVector& dqe,
                               FootRole foot) const;
  ExtendedJacobian FootJacobian(const ExtendedVector& qe, FootRole foot) const;
  Eigen::Vector2d FootJacobianDotTimesVelocity(const ExtendedVector& qe, const ExtendedVector& dqe,
                                               FootRole foot) const;
  double ExtendedKineticEnergy(const ExtendedVector& qe, const ExtendedVector& dqe) const;
  double ExtendedPotentialEnergy(const ExtendedVector& qe) const;  // zero at z = 0
  // Angular momentum about +y of everything (links and rotors) about `point`.
  double AngularMomentum(const ExtendedVector& qe, const ExtendedVector& dqe,
                         const Eigen::Vector2d& point) const;
  // A single-support state as extended coordinates with the stance foot at
  // `stance_foot` (at rest).
  void ToExtended(const PlanarVector& q, const PlanarVector& dq, const Eigen::Vector2d& stance_foot,
                  ExtendedVector* qe, ExtendedVector* dqe) const;

  // --- Impact ----------------------------------------------------------------
  // Swing-foot touchdown from a single-support state just before impact.
  ImpactResult Impact(const PlanarVector& q_minus, const PlanarVector& dq_minus) const;

  // --- Bodies (rendering, tests) ---------------------------------------------
  // Pose of every body of bodies(), in the same order, in the extended model.
  std::vector<PlanarBodyPose> BodyPoses(const ExtendedVector& qe, const ExtendedVector& dqe) const;

  // The five absolute angles the linkage's bodies turn with:
  // (theta, theta + qA_st, theta + qB_st, theta + qA_sw, theta + qB_sw).
  static constexpr int kNumAngles = 5;

 private:
  // A point of the linkage, relative to a base point, as sum_k R(phi_k) v[k]
  // over the absolute angles phi (R: rotation about +y acting on (x, z)).
  using LeverSet = std::array<Eigen::Vector2d, kNumAngles>;

  // Mass matrix pattern of a set of bodies, in the absolute angles:
  // M_phi(j, k) = cos_(j, k) cos(phi_k - phi_j) + sin_(j, k) sin(phi_k - phi_j).
  struct AnglePattern {
    Eigen::Matrix<double, 5, 5> cos_coefficient = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 5> sin_coefficient = Eigen::Matrix<double, 5, 5>::Zero();
    LeverSet mass_lever{};  // sum_i m_i p_i[k]: the centre of mass times the mass
  };

  struct BodyLevers {
    LeverSet com{};           // relative to the torso origin
    int angle = 0;            // index of the body's absolute angle in phi
    double pitch_offset = 0;  // body pitch at the zero configuration
    double mass = 0;
    double inertia_yy = 0;
  };

  void BuildPatterns();

  PlanarRigidModelOptions options_;
  double total_mass_ = 0;
  double gear_ratio_ = 1;
  double rotor_inertia_ = 0;
  double motor_torque_limit_ = 0;
  double foot_radius_ = 0;
  double sagittal_asymmetry_ = 0;
  std::vector<PlanarBody> bodies_;
  std::vector<BodyLevers> body_levers_;
  LeverSet stance_foot_{};  // foot points relative to the torso origin
  LeverSet swing_foot_{};
  AnglePattern floating_;                             // bodies relative to the torso origin
  AnglePattern pinned_;                               // bodies relative to the stance foot
  PlanarMatrix rotor_mass_q_ = PlanarMatrix::Zero();  // rotor kinetic energy, in q
  PlanarInputMatrix input_matrix_ = PlanarInputMatrix::Zero();
  ExtendedInputMatrix extended_input_matrix_ = ExtendedInputMatrix::Zero();
};

}  // namespace marlo::plants
