#pragma once
// What a robot description says of the robot in physics: its joint servo, its contacts with the
// ground and what each link collides as. The physics (physics/humanoid.h) simulates with it.
#include <vector>

#include "walker/mpc/types.h"
#include "walker/robot/collision_shapes.h"

namespace physics {

// The servo is an explicit torque PD: its gains must suit the robot (a light robot's light
// links go unstable under a heavy robot's damping), so the robot description may set them.
struct PhysicsParams {
  double gravity = walker::kStandardGravity;  // along -z [m/s^2]; a run's is WalkerParams::g
  double dt = 0.001;            // physics step [s]
  double friction = 1.0;        // ground and sole friction coefficient
  double kp_leg = 8000.0;       // servo stiffness of the joints between the base and a foot [Nm/rad]
  double kd_leg = 60.0;         // their damping [Nms/rad]
  double kp_other = 300.0;      // arms, head, ... [Nm/rad]
  double kd_other = 6.0;        // both capped, joint by joint, to what the joint's load can take
                                // at dt (see Humanoid): a light hand or finger gets less
  // contact solver iterations per step: 16 meet every acceptance figure of the shipped
  // sessions (30 cost 20% more physics time for nothing the figures show)
  int solver_iterations = 16;
  // implicit damping: a velocity motor per leg joint, solved with the contacts, removes this
  // fraction of the velocity error each step (0: off; the explicit kd then applies alone;
  // the other joints always have the explicit kd); solved soft while standing (setStanding)
  double motor_damping = 0.0;
  // that damping solved soft while walking too, not only standing: a light robot's hard rows
  // trade impulses through the ground in double support until its soles bounce off it (a
  // 0.6 m robot falls within 7 steps with them, and walks every unpushed session without)
  bool soft_walking_damping = false;
  // compliant contact (a rubber sole): stiffness [N/m] and damping [Ns/m] of each contact
  // point; 0: Bullet's rigid contact
  double contact_stiffness = 0.0;
  double contact_damping = 0.0;
  // a sole's friction against spinning [m]: the largest torque about the ground's normal is this
  // times the sole's normal force, whatever its contact points (a rubber sole's patch resists
  // spinning even on one corner: (2/3) mu a for a patch of radius a under even pressure, 0.03
  // for 4.5 cm at mu = 1). Simulated as one row per sole (SoleSpin, physics/humanoid.cc).
  double spinning_friction = 0.0;
  // per-joint overrides
  struct JointGain {
    int q;  // index in q
    double kp, kd;
  };
  std::vector<JointGain> joint_gains;
  walker::CollisionSetup collision;  // meshes and soles (walker/robot/collision_shapes.h)
  // the shapes collisionShapes() makes of them, when made already (a robot description reads
  // every mesh once, as it loads); empty: the physics makes them
  std::vector<std::vector<walker::CollisionShape>> shapes;
};

}  // namespace physics
