#include "physics/humanoid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btDefaultMotionState.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodySolverConstraint.h>

namespace physics {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion btq(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {q.x(), q.y(), q.z(), q.w()};
}
btTransform btT(const Eigen::Isometry3d& T) { return btTransform(btq(T.linear()), bt(T.translation())); }
Eigen::Isometry3d eigT(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  T.translation() = eig(t.getOrigin());
  return T;
}

// A constraint row on one link of the robot alone (the ground, or nothing, on the other side):
// its Jacobian `jac` (the robot's dofs, base first), the robot's response to a unit impulse on
// it (one articulated-body pass), and the impulse that brings J v to `target` within
// [lower, upper], as Bullet's rows are set up (3.24's btMultiBodyConstraint::fillMultiBodyConstraint
// without a side B, a position error or a compliance).
btMultiBodySolverConstraint& oneSidedRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                         btMultiBody* mb, int link, const btScalar* jac, double target,
                                         double lower, double upper, btMultiBodyConstraint* org) {
  const int n = mb->getNumDofs() + 6;
  btMultiBodySolverConstraint& c = rows.expandNonInitializing();
  c.m_multiBodyA = mb;
  c.m_multiBodyB = nullptr;
  c.m_solverBodyIdA = c.m_solverBodyIdB = -1;
  c.m_linkA = link;
  c.m_linkB = -1;
  if (mb->getCompanionId() < 0) {
    mb->setCompanionId(data.m_deltaVelocities.size());
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + n);
  }
  c.m_deltaVelAindex = mb->getCompanionId();
  c.m_deltaVelBindex = -1;
  c.m_jacAindex = data.m_jacobians.size();
  c.m_jacBindex = -1;
  data.m_jacobians.resize(c.m_jacAindex + n);
  data.m_deltaVelocitiesUnitImpulse.resize(c.m_jacAindex + n);
  for (int i = 0; i < n; ++i) data.m_jacobians[c.m_jacAindex + i] = jac[i];
  mb->calcAccelerationDeltasMultiDof(&data.m_jacobians[c.m_jacAindex], &data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex],
                                     data.scratch_r, data.scratch_v);
  double d = 0, rel_vel = 0;
  for (int i = 0; i < n; ++i) {
    d += data.m_jacobians[c.m_jacAindex + i] * data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex + i];
    rel_vel += mb->getVelocityVector()[i] * data.m_jacobians[c.m_jacAindex + i];
  }
  c.m_jacDiagABInv = d > SIMD_EPSILON ? 1.0 / d : 0.0;
  c.m_friction = 0;
  c.m_appliedImpulse = 0;
  c.m_appliedPushImpulse = 0;
  c.m_rhs = (target - rel_vel) * c.m_jacDiagABInv;
  c.m_rhsPenetration = 0;
  c.m_cfm = 0;
  c.m_lowerLimit = lower;
  c.m_upperLimit = upper;
  c.m_orgConstraint = org;
  c.m_orgDofIndex = 0;
  c.m_contactNormal1.setZero();
  c.m_contactNormal2.setZero();
  c.m_relpos1CrossNormal.setZero();
  c.m_relpos2CrossNormal.setZero();
  return c;
}

// The simulation island of a robot: btMultiBodyDynamicsWorld joins all its colliders in one; -1
// without any. Bullet 3.24 gives a joint limit the island of its link's collider, else of its
// parent link's, and solves no constraint without an island: the limits of a joint whose link and
// parent link both have no collider were never enforced (our hip roll, between the hip yaw and
// hip pitch links: servoed past its 0.6 rad limit it went to 1.29 rad).
int robotIsland(const btMultiBody* mb) {
  if (mb->getBaseCollider()) return mb->getBaseCollider()->getIslandTag();
  for (int i = 0; i < mb->getNumLinks(); ++i)
    if (mb->getLink(i).m_collider) return mb->getLink(i).m_collider->getIslandTag();
  return -1;
}

// A joint's limits (Bullet's unilateral rows), made only while the joint is near one of them.
// Bullet makes both rows every step, each with two articulated-body passes to find its response
// (4 per joint, over every link: with 44 joints, 29% of the physics step); far from its limits
// a row takes no impulse (it would only stop the joint crossing within the step), so leaving
// it out changes nothing but the cost. Its island is the robot's (robotIsland).
class JointLimit : public btMultiBodyJointLimitConstraint {
 public:
  using btMultiBodyJointLimitConstraint::btMultiBodyJointLimitConstraint;
  int getIslandIdA() const override { return robotIsland(m_bodyA); }
  int getIslandIdB() const override { return robotIsland(m_bodyA); }
  static constexpr double kNear = 0.05;  // [rad or m], plus four steps at the joint's speed
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const double q = m_bodyA->getJointPos(m_linkA), v = m_bodyA->getJointVel(m_linkA);
    const double near = kNear + 4.0 * std::abs(v) * info.m_timeStep;
    if (q - m_lowerBound > near && m_upperBound - q > near) return;
    btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  }
};

// The implicit damping of a leg joint: a velocity motor whose row removes the fraction
// `motor_damping` of the joint's velocity error each step. Hard, the rows of all the leg
// joints are met exactly together with the contacts; that settles the load transfer at a
// lift-off, but with both feet down the two legs close a chain through the ground, the rows
// are redundant, and the solver trades impulses between them (the measured CoP jumps by
// centimetres from one step to the next). Soft, each row becomes a damper with the same rate
// on its own (impulse = the row's effective mass x kappa x the velocity error) whose
// regularised rows have one solution: a row of effective inverse mass d gets compliance
// r = d (1 - kappa) / kappa, i.e. 1/(d + r) = kappa / d and cfm (1 - kappa).
class LegDamper : public btMultiBodyJointMotor {
 public:
  LegDamper(btMultiBody* mb, int link, double kappa, double max_impulse)
      : btMultiBodyJointMotor(mb, link, 0.0, max_impulse), kappa_(kappa) {
    setTarget(0.0, false);
  }
  // hard: the row aims at v + kappa (v_target - v); soft: at v_target, regularised below
  void setTarget(double velocity, bool soft) {
    soft_ = soft;
    setVelocityTarget(velocity, soft ? 1.0 : kappa_);
  }
  // The row Bullet's btMultiBodyJointMotor makes (3.24: fillMultiBodyConstraint with the
  // motor's rhs), for half its cost. A joint motor names the same multibody on both sides, with
  // the joint's unit Jacobian on side A and zeros on side B; Bullet runs an articulated-body pass
  // for each side to find the row's response, and in every solver iteration a dot product and an
  // update over all the dofs for each side. B's are all zeros: here the row has side A alone, the
  // same row (the velocity change is A's response times the impulse either way). Its reported
  // constraint torques (+axis on the link, -axis on the same link for B) summed to zero: none.
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    if (m_numDofsFinalized != m_jacSizeBoth || m_maxAppliedImpulse == 0) return;
    const double q = m_bodyA->getJointPosMultiDof(m_linkA)[0], v = m_bodyA->getJointVelMultiDof(m_linkA)[0];
    const double target = std::clamp(
        m_kp * (m_erp * (m_desiredPosition - q) / info.m_timeStep) + v + m_kd * (m_desiredVelocity - v), -m_rhsClamp,
        m_rhsClamp);
    btMultiBodySolverConstraint& c =
        oneSidedRow(rows, data, m_bodyA, m_linkA, jacobianA(0), target, -m_maxAppliedImpulse, m_maxAppliedImpulse, this);
    if (soft_ && c.m_jacDiagABInv > 0) {
      c.m_jacDiagABInv *= kappa_;
      c.m_rhs *= kappa_;
      c.m_cfm = 1.0 - kappa_;
    }
  }

 private:
  double kappa_;
  bool soft_ = false;
};

// A sole's friction against spinning about the ground's normal: one row on the foot's angular
// velocity about z, bounded by spinning_friction times the sole's normal impulse (SoleSolver keeps
// the bound on the normal rows as they are solved). Bullet makes a torsional row per contact point
// instead (4 on a flat sole), each bounded by its own point's normal impulse; all four have the
// same Jacobian (the foot's rotation about the normal), so together they are this one row bounded
// by their sum. Each row costs a pass over every link to set up, and a dot product and an update
// over every dof in each solver iteration: with 44 joints the per-point rows were 14% of the step.
constexpr int kSoleSpinType = MAX_MULTIBODY_CONSTRAINT_TYPE + 1;

class SoleSpin : public btMultiBodyConstraint {
 public:
  SoleSpin(btMultiBody* mb, int link, double spinning_friction, btDispatcher* dispatcher)
      : btMultiBodyConstraint(mb, mb, link, link, 1, false, kSoleSpinType),
        mu_(spinning_friction),
        dispatcher_(dispatcher) {}
  void finalizeMultiDof() override {
    allocateJacobiansMultiDof();
    m_numDofsFinalized = m_jacSizeBoth;
  }
  int getIslandIdA() const override { return robotIsland(m_bodyA); }
  int getIslandIdB() const override { return robotIsland(m_bodyA); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo&) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    active_ = touching();
    if (!active_) return;
    const int n = m_bodyA->getNumDofs() + 6;
    jac_.resize(n);
    m_bodyA->fillConstraintJacobianMultiDof(m_linkA, btVector3(0, 0, 0), btVector3(0, 0, 1), btVector3(0, 0, 0),
                                            jac_.data(), data.scratch_r, data.scratch_v, data.scratch_m);
    // no torque until the solver has the sole's normal impulses (SoleSolver)
    oneSidedRow(rows, data, m_bodyA, m_linkA, jac_.data(), 0.0, 0.0, 0.0, this).m_friction = mu_;
  }
  void debugDraw(btIDebugDraw*) override {}
  // the impulse the last step's row took (Bullet writes it back), 0 if it had none
  double impulse() { return active_ ? getAppliedImpulse(0) : 0.0; }

 private:
  // the sole has contact points this step
  bool touching() const {
    const btCollisionObject* sole = m_bodyA->getLink(m_linkA).m_collider;
    for (int i = 0; i < dispatcher_->getNumManifolds(); ++i) {
      const btPersistentManifold* m = dispatcher_->getManifoldByIndexInternal(i);
      if ((m->getBody0() == sole || m->getBody1() == sole) && m->getNumContacts() > 0) return true;
    }
    return false;
  }
  double mu_;
  bool active_ = false;
  btDispatcher* dispatcher_;
  std::vector<btScalar> jac_;
};

// Bullet's multibody solver, with the soles' spinning rows (SoleSpin) bounded by spinning_friction
// times the sum of their sole's normal contact impulses as they are solved, as Bullet bounds each
// point's torsional row by that point's. Bullet solves the non-contact rows first in an
// iteration, then the contacts and their friction, and its torsional rows last: a spinning row
// solved only first leaves the lateral friction's last updates spinning the sole (at 0.01 m our
// soles turned 0.11 rad in all over the 40 s tour, against 0.054 with the rows solved last), so
// each is solved again at the end of every iteration.
class SoleSolver : public btMultiBodyConstraintSolver {
 public:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& info, btIDebugDraw* draw) override {
    spinRows(false);
    const btScalar r = btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, numBodies, manifolds,
                                                                         numManifolds, constraints, numConstraints, info, draw);
    spinRows(true);
    return r;
  }

 private:
  // each spinning row bounded by its sole's normal impulses so far, and solved again if `solve`
  void spinRows(bool solve) {
    for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
      btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints[i];
      if (c.m_orgConstraint->getConstraintType() != kSoleSpinType) continue;
      double normal = 0;
      for (int k = 0; k < m_multiBodyNormalContactConstraints.size(); ++k) {
        const btMultiBodySolverConstraint& n = m_multiBodyNormalContactConstraints[k];
        if ((n.m_multiBodyA == c.m_multiBodyA && n.m_linkA == c.m_linkA) ||
            (n.m_multiBodyB == c.m_multiBodyA && n.m_linkB == c.m_linkA))
          normal += n.m_appliedImpulse;
      }
      c.m_upperLimit = c.m_friction * std::max(normal, 0.0);  // m_friction: the row's spinning_friction
      c.m_lowerLimit = -c.m_upperLimit;
      if (solve) resolveSingleConstraintRowGeneric(c);
    }
  }
};

// The largest rate dt M^-1 Kd (or dt^2 M^-1 Kp) the explicit servo off the legs may have: half of
// what a step can take before it rings at half the step's rate
constexpr double kMaxServoRate = 1.0;
// The largest rate dt^2 M^-1 Kp of a leg (4 rings): our humanoid's legs are at 2.1
constexpr double kMaxLegStiffnessRate = 2.5;

// Scales `gain` over `joints` (q indices) down together until the largest rate of h M^-1 K there
// is at most `most`; Mi is M^-1 (the floating base's 6 first). That rate is the largest
// eigenvalue of the symmetric K^1/2 M^-1 K^1/2, times h.
void capRate(const Eigen::MatrixXd& Mi, const std::vector<int>& joints, double h, double most, Eigen::VectorXd& gain) {
  const int n = static_cast<int>(joints.size());
  if (n == 0) return;
  Eigen::MatrixXd S(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      S(a, b) = std::sqrt(gain[joints[a]] * gain[joints[b]]) * Mi(6 + joints[a], 6 + joints[b]);
  const double rate = h * Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  if (rate > most)
    for (int k : joints) gain[k] *= most / rate;
}

}  // namespace

struct Humanoid::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  SoleSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btStaticPlaneShape plane{btVector3(0, 0, 1), 0};
  std::unique_ptr<btRigidBody> ground;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<JointLimit>> limits;
  std::vector<std::unique_ptr<LegDamper>> motors;  // by q index; null where the damping is explicit
  std::unique_ptr<SoleSpin> spin[2];                // per foot; null without spinning friction
  struct Obstacle {
    std::unique_ptr<btBoxShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;  // a moving one's pose, set before each step
    std::unique_ptr<btRigidBody> body;
    Eigen::Isometry3d pose;                        // at t = 0
    Eigen::Vector3d velocity;
  };
  std::vector<Obstacle> obstacles;
};

// The model has checked that the inertia is physical (robot_model.cc). Already diagonal: the
// link's own axes, so that a robot without products of inertia is simulated exactly as it
// always was.
void principalAxes(const walker::RobotLink& l, Eigen::Isometry3d& body, Eigen::Vector3d& moments) {
  body = Eigen::Isometry3d::Identity();
  body.translation() = l.com;
  const Eigen::Matrix3d& I = l.inertia;
  const Eigen::Matrix3d off = I - Eigen::Matrix3d(I.diagonal().asDiagonal());
  if (!(off.cwiseAbs().maxCoeff() > 1e-12 * I.diagonal().cwiseAbs().maxCoeff())) {
    moments = I.diagonal();
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Matrix3d R = es.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  body.linear() = R;
  moments = es.eigenvalues();
}

Humanoid::Humanoid(const walker::RobotModel& m, const int feet[2], const PhysicsParams& p,
                   const Eigen::Isometry3d& base, const Eigen::VectorXd& q0)
    : m_(m), p_(p), w_impl_(std::make_unique<Impl>()), data_(m) {
  feet_link_[0] = feet[0];
  feet_link_[1] = feet[1];
  addBody();
  addColliders();
  addGround();
  const Legs legs = setInitialState(base, q0);
  setServoGains(q0, legs);
  addLegDampers(legs);
  btAlignedObjectArray<btQuaternion> wq;
  btAlignedObjectArray<btVector3> wv;
  mb_->forwardKinematics(wq, wv);
  mb_->updateCollisionObjectWorldTransforms(wq, wv);
  readState();
}

// The multibody: a floating base and a link per joint, the URDF's joint limits, the world's
// gravity and solver.
void Humanoid::addBody() {
  auto& W = *w_impl_;
  const walker::RobotModel& m = m_;
  const PhysicsParams& p = p_;
  const auto& links = m.links();
  const int nl = static_cast<int>(links.size()) - 1;
  body_.resize(links.size());
  std::vector<Eigen::Vector3d> moments(links.size());  // in body_'s axes
  for (size_t k = 0; k < links.size(); ++k) principalAxes(links[k], body_[k], moments[k]);
  auto inertia = [&](int k) { return links[k].mass > 0 ? bt(moments[k]) : btVector3(1e-8, 1e-8, 1e-8); };
  auto mass = [](const walker::RobotLink& l) { return l.mass > 0 ? l.mass : 1e-4; };

  W.mb = std::make_unique<btMultiBody>(nl, mass(links[0]), inertia(0), false, false);
  mb_ = W.mb.get();
  for (int k = 1; k <= nl; ++k) {
    const walker::RobotJoint& j = m.joints()[links[k].parent_joint];
    const Eigen::Matrix3d& Rp = body_[j.parent].linear();  // parent body axes, in the parent link frame
    const Eigen::Matrix3d& Rk = body_[k].linear();         // this body's, in this link frame
    // parent body -> this body at q = 0 (Bullet rotates vectors from the parent's frame into this one)
    const btQuaternion rot = btq(Rk.transpose() * j.origin.linear().transpose() * Rp);
    const btVector3 pivot = bt(Rp.transpose() * (j.origin.translation() - links[j.parent].com));  // parent CoM to pivot
    const btVector3 com = bt(Rk.transpose() * links[k].com);  // pivot to this CoM, this body's axes
    const btVector3 axis = bt(Rk.transpose() * j.axis);
    switch (j.type) {
      case walker::RobotJoint::Type::Revolute:
      case walker::RobotJoint::Type::Continuous:
        mb_->setupRevolute(k - 1, mass(links[k]), inertia(k), j.parent - 1, rot, axis, pivot, com, true);
        break;
      case walker::RobotJoint::Type::Prismatic:
        mb_->setupPrismatic(k - 1, mass(links[k]), inertia(k), j.parent - 1, rot, axis, pivot, com, true);
        break;
      case walker::RobotJoint::Type::Fixed:
        mb_->setupFixed(k - 1, mass(links[k]), inertia(k), j.parent - 1, rot, pivot, com, true);
        break;
    }
  }
  mb_->finalizeMultiDof();
  mb_->setLinearDamping(0.0);
  mb_->setAngularDamping(0.0);
  mb_->setHasSelfCollision(false);
  mb_->setUseGyroTerm(true);
  W.world.addMultiBody(mb_);
  // the URDF's joint limits, as unilateral constraints
  for (const auto& j : m.joints())
    if (j.q >= 0 && j.type != walker::RobotJoint::Type::Continuous && j.lower > -1e299 && j.upper < 1e299) {
      W.limits.push_back(std::make_unique<JointLimit>(mb_, j.child - 1, j.lower, j.upper));
      W.world.addMultiBodyConstraint(W.limits.back().get());
    }
  W.world.setGravity(btVector3(0, 0, -p.gravity));
  W.world.getSolverInfo().m_numIterations = p.solver_iterations;
  // Coulomb friction in both tangent directions (Bullet's default has one, along the
  // sliding velocity, which lets a sole slip sideways and spin)
  W.world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
}

// What each link collides as (walker/robot/collision_shapes.h), in each link's CoM frame.
void Humanoid::addColliders() {
  auto& W = *w_impl_;
  const PhysicsParams& p = p_;
  const auto& links = m_.links();
  const int nl = static_cast<int>(links.size()) - 1;
  shapes_ = p.shapes.empty() ? walker::collisionShapes(m_, p.collision, feet_link_) : p.shapes;
  for (int k = 0; k <= nl; ++k) {
    if (shapes_[k].empty()) continue;
    auto compound = std::make_unique<btCompoundShape>();
    const Eigen::Isometry3d com_inv = body_[k].inverse();
    for (const walker::CollisionShape& g : shapes_[k]) {
      std::unique_ptr<btCollisionShape> s;
      switch (g.kind) {
        case walker::CollisionShape::Kind::Box: s = std::make_unique<btBoxShape>(bt(g.size / 2)); break;
        case walker::CollisionShape::Kind::Sphere: s = std::make_unique<btSphereShape>(g.size.x()); break;
        case walker::CollisionShape::Kind::Cylinder:
          s = std::make_unique<btCylinderShapeZ>(btVector3(g.size.x(), g.size.y(), g.size.z() / 2));
          break;
        case walker::CollisionShape::Kind::ConvexHull: {
          auto hull = std::make_unique<btConvexHullShape>();
          for (const Eigen::Vector3d& v : g.points) hull->addPoint(bt(v), false);
          hull->recalcLocalAabb();
          s = std::move(hull);
          break;
        }
      }
      s->setMargin(0.001);
      compound->addChildShape(btT(com_inv * g.origin), s.get());
      W.shapes.push_back(std::move(s));
    }
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb_, k - 1);
    col->setCollisionShape(compound.get());
    col->setFriction(p.friction);
    col->setRollingFriction(0.0);
    col->setSpinningFriction(0.0);  // the soles' is SoleSpin's (see addGround)
    if (p.contact_stiffness > 0) col->setContactStiffnessAndDamping(p.contact_stiffness, p.contact_damping);
    W.shapes.push_back(std::move(compound));
    W.world.addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter,
                               btBroadphaseProxy::StaticFilter);  // robot against the ground only
    if (k == 0) mb_->setBaseCollider(col.get());
    else mb_->getLink(k - 1).m_collider = col.get();
    W.colliders.push_back(std::move(col));
  }
}

// The ground: a plane at z = 0 with the soles' friction.
void Humanoid::addGround() {
  auto& W = *w_impl_;
  const PhysicsParams& p = p_;
  btRigidBody::btRigidBodyConstructionInfo gi(0.0, nullptr, &W.plane);
  W.ground = std::make_unique<btRigidBody>(gi);
  W.ground->setFriction(p.friction);
  // No torsional rows of Bullet's: 3.24 combines a pair's spinning friction as
  // spin_a mu_b + spin_b mu_a, not as a product, so the ground's 1 (for a product) made the soles'
  // 0.01 m a 1.01 m per contact point, and each point a row. The soles' is one row each (SoleSpin).
  W.ground->setSpinningFriction(0.0);
  W.world.addRigidBody(W.ground.get(), btBroadphaseProxy::StaticFilter, btBroadphaseProxy::AllFilter);
  if (p.spinning_friction > 0)
    for (int f = 0; f < 2; ++f) {
      W.spin[f] = std::make_unique<SoleSpin>(mb_, feet_link_[f] - 1, p.spinning_friction, &W.dispatcher);
      W.world.addMultiBodyConstraint(W.spin[f].get());
    }
}

// The robot at rest at `base` and `q0`, the servo holding it there; which joints are the legs'.
Humanoid::Legs Humanoid::setInitialState(const Eigen::Isometry3d& base, const Eigen::VectorXd& q0) {
  const walker::RobotModel& m = m_;
  const PhysicsParams& p = p_;
  // initial state
  mb_->setBaseWorldTransform(btT(base * body_[0]));
  const int nq = m.nq();
  q_ = q0;
  dq_ = Eigen::VectorXd::Zero(nq);
  qref_ = q0;
  dqref_ = Eigen::VectorXd::Zero(nq);
  tau_ = Eigen::VectorXd::Zero(nq);
  tauff_ = Eigen::VectorXd::Zero(nq);
  kp_.resize(nq);
  kd_.resize(nq);
  Legs L;
  L.leg.assign(nq, false);
  for (int k = 0; k < nq; ++k) {
    const walker::RobotJoint& j = m.qJoint(k);
    mb_->setJointPos(j.child - 1, q0[k]);
    for (int f = 0; f < 2; ++f)
      for (int l = feet_link_[f]; l > 0; l = m.parentLink(l))
        if (l == j.child) {
          L.leg[k] = true;
          L.chain[f].push_back(k);
        }
    kp_[k] = L.leg[k] ? p.kp_leg : p.kp_other;
    kd_[k] = L.leg[k] ? p.kd_leg : p.kd_other;
  }
  return L;
}

void Humanoid::setServoGains(const Eigen::VectorXd& q0, const Legs& legs) {
  const walker::RobotModel& m = m_;
  const PhysicsParams& p = p_;
  const int nq = m.nq();
  const std::vector<bool>& leg = legs.leg;
  // The explicit PD of a joint off the legs is stable at dt only for a load heavy enough:
  // kd dt / I and kp dt^2 / I below 1/2, I being the inertia of everything beyond the joint
  // about its axis (a 0.2 kg finger has 1e-5 kg m^2: kd at most 0.005) -- the joint's diagonal
  // entry of the inertia matrix M (for a slider, the mass it carries). The default gains are
  // capped there joint by joint; the legs have the implicit damping (motor_damping), and a
  // description's per-joint gains are taken as given.
  {
    walker::RobotData d(m);
    walker::forwardKinematics(m, Eigen::Isometry3d::Identity(), q0, d);
    const Eigen::MatrixXd M = walker::massMatrix(m, d);
    for (int k = 0; k < nq; ++k) {
      if (leg[k]) continue;
      const double I = M(6 + k, 6 + k);
      kd_[k] = std::min(kd_[k], 0.5 * I / p.dt);
      kp_[k] = std::min(kp_[k], 0.5 * I / (p.dt * p.dt));
    }
    // Joint by joint is not enough where light links hang in a chain: the elbow turns the
    // light upper arm too, and the shoulder and elbow ring together at half the step's rate
    // (a 0.6 m robot's arms did, and shook its feet by 20 N a step). Together, explicit gains
    // are stable while the largest rate of dt M^-1 Kd (and dt^2 M^-1 Kp) over the joints off
    // the legs stays below 2, M the floating robot's inertia matrix; past kMaxServoRate
    // those gains are scaled down together until it does not.
    std::vector<int> off;
    for (int k = 0; k < nq; ++k)
      if (!leg[k]) off.push_back(k);
    const Eigen::MatrixXd Mi = M.inverse();
    capRate(Mi, off, p.dt, kMaxServoRate, kd_);
    capRate(Mi, off, p.dt * p.dt, kMaxServoRate, kp_);
    // A leg's stiffness is explicit too (its damping is the implicit motors'): with its foot in
    // the air, the light foot rings on the ankle past a rate of 4. Ours is at 2.1; a 0.6 m
    // robot's was at 12, and its stance foot rang itself off the ground.
    for (int f = 0; f < 2; ++f) capRate(Mi, legs.chain[f], p.dt * p.dt, kMaxLegStiffnessRate, kp_);
  }
  for (const auto& g : p.joint_gains) {
    kp_[g.q] = g.kp;
    kd_[g.q] = g.kd;
  }
}

void Humanoid::addLegDampers(const Legs& legs) {
  auto& W = *w_impl_;
  const walker::RobotModel& m = m_;
  const PhysicsParams& p = p_;
  const int nq = m.nq();
  // implicit damping on the leg joints, where the explicit damping of the light links below
  // them is unstable at 1 ms; the arms' explicit PD is stable, and each motor is a constraint
  // row more in every solver iteration
  W.motors.resize(nq);
  if (p.motor_damping > 0)
    for (int k = 0; k < nq; ++k) {
      const walker::RobotJoint& j = m.qJoint(k);
      if (!legs.leg[k]) continue;
      W.motors[k] = std::make_unique<LegDamper>(mb_, j.child - 1, p.motor_damping, j.effort * p.dt);
      W.world.addMultiBodyConstraint(W.motors[k].get());
    }
}

Humanoid::~Humanoid() {
  auto& W = *w_impl_;
  for (auto& l : W.limits) W.world.removeMultiBodyConstraint(l.get());
  for (auto& mo : W.motors)
    if (mo) W.world.removeMultiBodyConstraint(mo.get());
  for (auto& sp : W.spin)
    if (sp) W.world.removeMultiBodyConstraint(sp.get());
  for (auto& c : W.colliders) W.world.removeCollisionObject(c.get());
  W.world.removeRigidBody(W.ground.get());
  for (auto& o : W.obstacles) W.world.removeRigidBody(o.body.get());
  W.world.removeMultiBody(mb_);
}

void Humanoid::setTargets(const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  qref_ = q;
  dqref_ = dq;
  tauff_.setZero();
}

void Humanoid::setTargets(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau) {
  qref_ = q;
  dqref_ = dq;
  tauff_ = tau;
}

void Humanoid::push(int link, const Eigen::Vector3d& force, double duration) {
  // the impulse as asked, force x duration: whole steps at the force, then the step the push
  // ends in at the fraction of it the push covers (a push shorter than a step acts on one
  // step, scaled; rounding to whole steps dropped it, or made 1.5 ms 2)
  const double steps = duration / p_.dt;
  const long whole = static_cast<long>(std::floor(steps + 1e-9));
  const double rest = steps - static_cast<double>(whole);
  pushes_.push_back({link, force, steps_ + whole, rest > 1e-9 ? rest : 0.0});
}

void Humanoid::addObstacle(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, const Eigen::Vector3d& velocity) {
  auto& W = *w_impl_;
  Impl::Obstacle o;
  o.pose = pose;
  o.velocity = velocity;
  o.shape = std::make_unique<btBoxShape>(bt(size / 2));
  o.shape->setMargin(0.001);
  const bool moves = velocity.squaredNorm() > 0;
  if (moves) o.motion = std::make_unique<btDefaultMotionState>(btT(pose));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, o.motion.get(), o.shape.get());
  info.m_startWorldTransform = btT(pose);
  o.body = std::make_unique<btRigidBody>(info);
  o.body->setFriction(p_.friction);
  o.body->setSpinningFriction(0.0);
  if (moves) {  // kinematic: Bullet takes its velocity from the poses of consecutive steps
    o.body->setCollisionFlags(o.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    o.body->setActivationState(DISABLE_DEACTIVATION);
  }
  // in the ground's group, which the robot's links collide with (addColliders); against the robot
  // only: the ground and other boxes move nothing of it
  W.world.addRigidBody(o.body.get(), btBroadphaseProxy::StaticFilter, btBroadphaseProxy::DefaultFilter);
  W.obstacles.push_back(std::move(o));
}

void Humanoid::step() {
  // torque PD, within the effort limits, re-applied every step; with the damping motors the
  // damping is theirs, solved with the contacts
  for (int k = 0; k < m_.nq(); ++k) {
    const walker::RobotJoint& j = m_.qJoint(k);
    LegDamper* motor = w_impl_->motors[k].get();
    double t = tauff_[k] + kp_[k] * (qref_[k] - q_[k]) + (motor ? 0.0 : kd_[k] * (dqref_[k] - dq_[k]));
    if (motor) motor->setTarget(dqref_[k], standing_ || p_.soft_walking_damping);
    if (j.effort > 0) t = std::clamp(t, -j.effort, j.effort);
    tau_[k] = t;
    mb_->addJointTorque(j.child - 1, t);
  }
  for (const Push& ps : pushes_)
    if (steps_ < ps.until || (steps_ == ps.until && ps.last_fraction > 0)) {
      const Eigen::Vector3d f = steps_ < ps.until ? ps.force : Eigen::Vector3d(ps.force * ps.last_fraction);
      if (ps.link == 0) mb_->addBaseForce(bt(f));
      else mb_->addLinkForce(ps.link - 1, bt(f));
    }
  for (Impl::Obstacle& o : w_impl_->obstacles)  // the moving ones where they are at the step's end
    if (o.motion) {
      Eigen::Isometry3d T = o.pose;
      T.translation() += o.velocity * (static_cast<double>(steps_ + 1) * p_.dt);
      o.motion->setWorldTransform(btT(T));
    }
  w_impl_->world.stepSimulation(p_.dt, 0);  // maxSubSteps = 0: exactly one step of dt
  ++steps_;
  readState();
}

void Humanoid::readState() {
  const auto& links = m_.links();
  base_ = eigT(mb_->getBaseWorldTransform()) * body_[0].inverse();
  w_ = eig(mb_->getBaseOmega());
  v_ = eig(mb_->getBaseVel()) + w_.cross(base_.linear() * (-links[0].com));
  for (int k = 0; k < m_.nq(); ++k) {
    const int l = m_.qJoint(k).child - 1;
    q_[k] = mb_->getJointPos(l);
    dq_[k] = mb_->getJointVel(l);
  }
  // contact forces per foot: the impulses of the last step over dt
  for (auto& f : feet_) f = FootSensor{};
  Eigen::Vector3d moment[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  auto& W = *w_impl_;
  const int nm = W.dispatcher.getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    btPersistentManifold* man = W.dispatcher.getManifoldByIndexInternal(i);
    const auto* a = btMultiBodyLinkCollider::upcast(man->getBody0());
    const auto* b = btMultiBodyLinkCollider::upcast(man->getBody1());
    const btMultiBodyLinkCollider* robot = a ? a : b;
    if (!robot || (a && b)) continue;
    const int link = robot->m_link + 1;
    int f = -1;
    for (int s = 0; s < 2; ++s)
      if (link == feet_link_[s]) f = s;
    if (f < 0) continue;
    for (int c = 0; c < man->getNumContacts(); ++c) {
      const btManifoldPoint& pt = man->getContactPoint(c);
      if (pt.getAppliedImpulse() <= 0) continue;
      // the force on the robot: the normal points from B to A
      Eigen::Vector3d n = eig(pt.m_normalWorldOnB);
      if (robot == b) n = -n;
      Eigen::Vector3d fc = n * (pt.getAppliedImpulse() / p_.dt);
      fc += eig(pt.m_lateralFrictionDir1) * (pt.m_appliedImpulseLateral1 / p_.dt) * (robot == b ? -1.0 : 1.0);
      fc += eig(pt.m_lateralFrictionDir2) * (pt.m_appliedImpulseLateral2 / p_.dt) * (robot == b ? -1.0 : 1.0);
      const Eigen::Vector3d pos = eig(robot == a ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
      feet_[f].force += fc;
      moment[f] += pos * fc.z();
      if (feet_[f].points < FootSensor::kMaxPoints) feet_[f].point[feet_[f].points] = {pos, fc};
      ++feet_[f].points;
    }
  }
  for (int f = 0; f < 2; ++f) {
    if (feet_[f].force.z() > 1e-9) feet_[f].cop = (moment[f] / feet_[f].force.z()).head<2>();
    if (W.spin[f]) feet_[f].spin_torque = W.spin[f]->impulse() / p_.dt;
  }
  walker::forwardKinematics(m_, base_, q_, data_);
  com_ = walker::centerOfMass(m_, data_);
}

bool Humanoid::cop(Eigen::Vector2d& out) const {
  const double fz = normalForce();
  if (!(fz > 1e-9)) return false;
  out = (feet_[0].cop * feet_[0].force.z() + feet_[1].cop * feet_[1].force.z()) / fz;
  return true;
}

Eigen::Isometry3d Humanoid::linkPose(int link) const {
  const Eigen::Isometry3d com_inv = body_[static_cast<size_t>(link)].inverse();
  if (link == 0) return eigT(mb_->getBaseWorldTransform()) * com_inv;
  return eigT(mb_->getLink(link - 1).m_cachedWorldTransform) * com_inv;
}

Eigen::Vector3d Humanoid::bulletCom() const {
  Eigen::Vector3d c = eig(mb_->getBaseWorldTransform().getOrigin()) * mb_->getBaseMass();
  double M = mb_->getBaseMass();
  for (int i = 0; i < mb_->getNumLinks(); ++i) {
    c += eig(mb_->getLink(i).m_cachedWorldTransform.getOrigin()) * mb_->getLink(i).m_mass;
    M += mb_->getLink(i).m_mass;
  }
  return c / M;
}

const Eigen::Vector3d& Humanoid::comVelocity() {
  if (com_vel_step_ == steps_) return com_vel_;
  com_vel_ = walker::comVelocity(m_, data_, v_, w_, dq_);  // data_: the kinematics of the last readState
  com_vel_step_ = steps_;
  return com_vel_;
}

double Humanoid::bulletMass() const {
  double M = mb_->getBaseMass();
  for (int i = 0; i < mb_->getNumLinks(); ++i) M += mb_->getLink(i).m_mass;
  return M;
}

}  // namespace physics
