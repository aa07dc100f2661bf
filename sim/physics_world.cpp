#include "sim/physics_world.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <ode/ode.h>

namespace aspectlab::sim {
namespace {

// ODE's state outside its worlds, so that worlds step on several threads at once (a server's
// workers): the library is initialised once, and each thread gets its own collision data the
// first time it touches a world.
void ode_for_this_thread() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  thread_local const bool allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  if (!allocated) throw std::runtime_error("ODE could not allocate its data for this thread");
}

// quickStep reorders its constraints with ODE's one process-wide random generator: each world
// keeps its own generator state and lends it to ODE for its step, so what a seed gives does not
// depend on what other worlds step meanwhile.
std::mutex& ode_random_mutex() {
  static std::mutex m;
  return m;
}

Eigen::Quaterniond to_eigen(const dReal* q) { return {q[0], q[1], q[2], q[3]}; }

void set_ode_rotation(dBodyID b, const Eigen::Quaterniond& q) {
  const dQuaternion dq{q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
}

struct BodyInfo {
  dBodyID body = nullptr;
  Eigen::Vector3d com;  // the centre of mass in the body's given frame (ODE needs it at the origin)
  BodyOptions options;
};

struct GeomInfo {
  int body = kStatic;
  int part = 0;  // which part of its body
  double friction = 0.5;
  std::optional<Eigen::AlignedBox2d> extent;  // a bounded plane (the table top): contacts inside only
};

}  // namespace

struct PhysicsWorld::Impl {
  dWorldID world = nullptr;
  // Its own threading implementation: ODE's default one is shared by every world in the process
  // and aborts (ReleaseAJob / WaitWakeup) when two threads step at once.
  dThreadingImplementationID threading = nullptr;
  unsigned long random_seed = 0;  // this world's state of quickStep's generator
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  std::vector<BodyInfo> bodies;
  std::vector<GeomInfo> geoms;   // indexed by the geom's data
  std::vector<dJointID> joints;  // null once removed
  std::vector<dJointFeedback> feedback;
  struct Touch {
    int body_a, part_a, body_b, part_b;
  };
  std::vector<Touch> feedback_pairs;
  std::map<std::pair<int, int>, double> forces;             // (body, body), body ids ordered
  std::map<std::tuple<int, int, int>, double> part_forces;  // (body, other body, other's part)

  const GeomInfo& info(dGeomID g) const { return geoms[reinterpret_cast<std::size_t>(dGeomGetData(g))]; }

  bool collide(int a, int b) const {
    if (a == kStatic && b == kStatic) return false;
    if (a == b) return false;
    if (a == kStatic || b == kStatic) return bodies[std::size_t(a == kStatic ? b : a)].options.collide_static;
    const int ga = bodies[std::size_t(a)].options.group, gb = bodies[std::size_t(b)].options.group;
    return ga == 0 || ga != gb;
  }

  static void near_callback(void* data, dGeomID ga, dGeomID gb) {
    auto* self = static_cast<Impl*>(data);
    const GeomInfo& a = self->info(ga);
    const GeomInfo& b = self->info(gb);
    if (!self->collide(a.body, b.body)) return;
    constexpr int kMax = 8;
    dContact c[kMax];
    const int n = dCollide(ga, gb, kMax, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      const dReal* at = c[i].geom.pos;
      const auto outside = [&](const GeomInfo& g) {
        return g.extent && !g.extent->contains(Eigen::Vector2d(at[0], at[1]));
      };
      if (outside(a) || outside(b)) continue;  // past the table's edge: nothing to stand on
      // Coulomb friction as a coefficient (dContactApprox1), soft to stop jitter (notes).
      c[i].surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
      c[i].surface.mu = std::min(a.friction, b.friction);
      c[i].surface.soft_cfm = 1e-5;
      c[i].surface.soft_erp = 0.2;
      dJointID j = dJointCreateContact(self->world, self->contacts, &c[i]);
      dJointAttach(j, dGeomGetBody(ga), dGeomGetBody(gb));
      if (self->feedback.size() < self->feedback.capacity()) {
        self->feedback.emplace_back();
        dJointSetFeedback(j, &self->feedback.back());
        self->feedback_pairs.push_back({a.body, a.part, b.body, b.part});
      }
    }
  }

  dGeomID new_geom(dGeomID g, int body, double friction, int part = 0) {
    dGeomSetData(g, reinterpret_cast<void*>(geoms.size()));
    geoms.push_back({body, part, friction, std::nullopt});
    return g;
  }

  dBodyID body_or_null(int b) const { return b == kStatic ? nullptr : bodies.at(std::size_t(b)).body; }

  dJointID joint(int j) const {
    if (j < 0 || std::size_t(j) >= joints.size() || !joints[std::size_t(j)])
      throw std::out_of_range("no joint " + std::to_string(j));
    return joints[std::size_t(j)];
  }

  int keep(dJointID j) {
    joints.push_back(j);
    return int(joints.size()) - 1;
  }
};

PhysicsWorld::PhysicsWorld(std::uint64_t seed, double step_s, Eigen::Vector3d gravity)
    : impl_(std::make_unique<Impl>()), step_s_(step_s) {
  ode_for_this_thread();
  impl_->random_seed = static_cast<unsigned long>(seed);  // quickStep's generator (notes)
  impl_->world = dWorldCreate();
  impl_->threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(impl_->world, dThreadingImplementationGetFunctions(impl_->threading),
                                       impl_->threading);
  dWorldSetGravity(impl_->world, gravity.x(), gravity.y(), gravity.z());
  dWorldSetContactSurfaceLayer(impl_->world, 0.001);
  dWorldSetQuickStepNumIterations(impl_->world, 20);
  impl_->space = dSimpleSpaceCreate(nullptr);  // a dozen geoms: brute force beats hashing
  impl_->contacts = dJointGroupCreate(0);
  impl_->feedback.reserve(512);
  impl_->new_geom(dCreatePlane(impl_->space, 0, 0, 1, -2.0), kStatic, 1.0);  // the floor, far below
}

PhysicsWorld::~PhysicsWorld() {
  dJointGroupDestroy(impl_->contacts);
  dSpaceDestroy(impl_->space);
  dWorldDestroy(impl_->world);
  dThreadingImplementationShutdownProcessing(impl_->threading);
  dThreadingFreeImplementation(impl_->threading);
}

void PhysicsWorld::add_table(const TableSpec& t) {
  // The top as a plane bounded to the table's rectangle: ODE's box-box test misses contacts for
  // some exactly axis-aligned poses (a cube turned 180 degrees fell through a box table), its
  // plane test does not.
  impl_->new_geom(dCreatePlane(impl_->space, 0, 0, 1, 0), kStatic, t.friction);
  const Eigen::Vector2d half = t.size.head<2>() / 2;
  impl_->geoms.back().extent = Eigen::AlignedBox2d(t.center - half, t.center + half);
}

int PhysicsWorld::add_body(const std::vector<Part>& parts, const Eigen::Isometry3d& pose, BodyOptions options) {
  if (parts.empty()) throw std::invalid_argument("a body needs parts");
  const int id = int(impl_->bodies.size());
  dBodyID body = dBodyCreate(impl_->world);
  dMass total;
  dMassSetZero(&total);
  for (const Part& p : parts) {
    dMass m;
    if (p.shape == Part::Shape::Box)
      dMassSetBoxTotal(&m, p.mass, p.size.x(), p.size.y(), p.size.z());
    else
      dMassSetCylinderTotal(&m, p.mass, 3, p.size.x() / 2, p.size.z());
    dMatrix3 R;
    const Eigen::Matrix3d r = p.offset.linear();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R[i * 4 + j] = r(i, j);
    R[3] = R[7] = R[11] = 0;
    dMassRotate(&m, R);
    const Eigen::Vector3d t = p.offset.translation();
    dMassTranslate(&m, t.x(), t.y(), t.z());
    dMassAdd(&total, &m);
  }
  const Eigen::Vector3d com(total.c[0], total.c[1], total.c[2]);
  dMassTranslate(&total, -com.x(), -com.y(), -com.z());  // ODE wants the centre of mass at the origin (notes)
  dBodySetMass(body, &total);
  for (std::size_t k = 0; k < parts.size() && options.geometry; ++k) {
    const Part& p = parts[k];
    dGeomID g = p.shape == Part::Shape::Box ? dCreateBox(impl_->space, p.size.x(), p.size.y(), p.size.z())
                                            : dCreateCylinder(impl_->space, p.size.x() / 2, p.size.z());
    impl_->new_geom(g, id, p.friction, int(k));
    dGeomSetBody(g, body);
    const Eigen::Vector3d t = p.offset.translation() - com;
    dGeomSetOffsetPosition(g, t.x(), t.y(), t.z());
    const Eigen::Quaterniond q(p.offset.linear());
    const dQuaternion dq{q.w(), q.x(), q.y(), q.z()};
    dGeomSetOffsetQuaternion(g, dq);
  }
  impl_->bodies.push_back({body, com, options});
  set_pose(id, pose);
  return id;
}

int PhysicsWorld::add_sphere(double radius, double mass, double friction, const Eigen::Vector3d& position,
                             BodyOptions options) {
  const int id = int(impl_->bodies.size());
  dBodyID body = dBodyCreate(impl_->world);
  dMass m;
  dMassSetSphereTotal(&m, mass, radius);
  dBodySetMass(body, &m);
  dGeomID g = impl_->new_geom(dCreateSphere(impl_->space, radius), id, friction);
  dGeomSetBody(g, body);
  impl_->bodies.push_back({body, Eigen::Vector3d::Zero(), options});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  set_pose(id, pose);
  return id;
}

Eigen::Isometry3d PhysicsWorld::pose(int b) const {
  const BodyInfo& info = impl_->bodies.at(std::size_t(b));
  const dReal* p = dBodyGetPosition(info.body);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = to_eigen(dBodyGetQuaternion(info.body)).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]) - T.linear() * info.com;
  return T;
}

void PhysicsWorld::set_pose(int b, const Eigen::Isometry3d& pose) {
  const BodyInfo& info = impl_->bodies.at(std::size_t(b));
  const Eigen::Vector3d c = pose * info.com;
  dBodySetPosition(info.body, c.x(), c.y(), c.z());
  set_ode_rotation(info.body, Eigen::Quaterniond(pose.linear()));
  dBodySetLinearVel(info.body, 0, 0, 0);
  dBodySetAngularVel(info.body, 0, 0, 0);
}

Eigen::Vector3d PhysicsWorld::linear_velocity(int b) const {
  const dReal* v = dBodyGetLinearVel(impl_->bodies.at(std::size_t(b)).body);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d PhysicsWorld::angular_velocity(int b) const {
  const dReal* v = dBodyGetAngularVel(impl_->bodies.at(std::size_t(b)).body);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d PhysicsWorld::centre_of_mass(int b) const {
  const dReal* p = dBodyGetPosition(impl_->bodies.at(std::size_t(b)).body);
  return {p[0], p[1], p[2]};
}

double PhysicsWorld::mass(int b) const {
  dMass m;
  dBodyGetMass(impl_->bodies.at(std::size_t(b)).body, &m);
  return m.mass;
}

void PhysicsWorld::set_kinematic(int b, bool kinematic) {
  dBodyID body = impl_->bodies.at(std::size_t(b)).body;
  if (kinematic)
    dBodySetKinematic(body);
  else
    dBodySetDynamic(body);
}

void PhysicsWorld::set_velocity(int b, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  dBodyID body = impl_->bodies.at(std::size_t(b)).body;
  dBodySetLinearVel(body, v.x(), v.y(), v.z());
  dBodySetAngularVel(body, w.x(), w.y(), w.z());
}

int PhysicsWorld::add_hinge(int a, int b, const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis) {
  dJointID j = dJointCreateHinge(impl_->world, nullptr);
  // ODE's hinge rate is body1's rotation relative to body2: attached as (b, a), a positive angle
  // and motor velocity turn b about the axis by the right-hand rule.
  dJointAttach(j, impl_->body_or_null(b), impl_->body_or_null(a));
  dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
  const Eigen::Vector3d n = axis.normalized();
  dJointSetHingeAxis(j, n.x(), n.y(), n.z());
  return impl_->keep(j);
}

int PhysicsWorld::add_ball(int a, int b, const Eigen::Vector3d& anchor) {
  dJointID j = dJointCreateBall(impl_->world, nullptr);
  dJointAttach(j, impl_->body_or_null(a), impl_->body_or_null(b));
  dJointSetBallAnchor(j, anchor.x(), anchor.y(), anchor.z());
  return impl_->keep(j);
}

int PhysicsWorld::add_fixed(int a, int b) {
  dJointID j = dJointCreateFixed(impl_->world, nullptr);
  dJointAttach(j, impl_->body_or_null(a), impl_->body_or_null(b));
  dJointSetFixed(j);
  return impl_->keep(j);
}

int PhysicsWorld::add_slider(int a, int b, const Eigen::Vector3d& axis) {
  dJointID j = dJointCreateSlider(impl_->world, nullptr);
  dJointAttach(j, impl_->body_or_null(b), impl_->body_or_null(a));  // as hinges: b's motion relative to a
  const Eigen::Vector3d n = axis.normalized();
  dJointSetSliderAxis(j, n.x(), n.y(), n.z());
  return impl_->keep(j);
}

double PhysicsWorld::slider_position(int j) const { return dJointGetSliderPosition(impl_->joint(j)); }

void PhysicsWorld::set_limits(int j, double lo, double hi) {
  dJointID joint = impl_->joint(j);
  if (dJointGetType(joint) == dJointTypeSlider) {
    dJointSetSliderParam(joint, dParamLoStop, lo);
    dJointSetSliderParam(joint, dParamHiStop, hi);
  } else {
    dJointSetHingeParam(joint, dParamLoStop, lo);
    dJointSetHingeParam(joint, dParamHiStop, hi);
  }
}

int PhysicsWorld::add_orientation_motor(int b) {
  dJointID j = dJointCreateAMotor(impl_->world, nullptr);
  dJointAttach(j, impl_->body_or_null(b), nullptr);
  dJointSetAMotorMode(j, dAMotorUser);
  dJointSetAMotorNumAxes(j, 3);
  dJointSetAMotorAxis(j, 0, 0, 1, 0, 0);
  dJointSetAMotorAxis(j, 1, 0, 0, 1, 0);
  dJointSetAMotorAxis(j, 2, 0, 0, 0, 1);
  return impl_->keep(j);
}

void PhysicsWorld::set_orientation_motor(int j, const Eigen::Vector3d& w, double max_torque) {
  dJointID joint = impl_->joint(j);
  const int params[3][2] = {{dParamVel, dParamFMax}, {dParamVel2, dParamFMax2}, {dParamVel3, dParamFMax3}};
  for (int i = 0; i < 3; ++i) {
    dJointSetAMotorParam(joint, params[i][0], w(i));
    dJointSetAMotorParam(joint, params[i][1], max_torque);
  }
}

void PhysicsWorld::remove_joint(int j) {
  dJointDestroy(impl_->joint(j));
  impl_->joints[std::size_t(j)] = nullptr;
}

void PhysicsWorld::set_motor(int j, double velocity, double max_torque) {
  dJointID joint = impl_->joint(j);
  if (dJointGetType(joint) == dJointTypeHinge) {
    dJointSetHingeParam(joint, dParamVel, velocity);
    dJointSetHingeParam(joint, dParamFMax, max_torque);
  } else if (dJointGetType(joint) == dJointTypeSlider) {
    dJointSetSliderParam(joint, dParamVel, velocity);
    dJointSetSliderParam(joint, dParamFMax, max_torque);
  } else if (dJointGetType(joint) == dJointTypeAMotor) {
    dJointSetAMotorParam(joint, dParamVel, velocity);
    dJointSetAMotorParam(joint, dParamFMax, max_torque);
  } else {
    throw std::invalid_argument("joint " + std::to_string(j) + " has no motor");
  }
}

double PhysicsWorld::hinge_angle(int j) const { return dJointGetHingeAngle(impl_->joint(j)); }

Eigen::Vector3d PhysicsWorld::hinge_anchor(int j) const {
  dVector3 a;
  dJointGetHingeAnchor(impl_->joint(j), a);
  return {a[0], a[1], a[2]};
}

Eigen::Vector3d PhysicsWorld::hinge_axis(int j) const {
  dVector3 a;
  dJointGetHingeAxis(impl_->joint(j), a);
  return {a[0], a[1], a[2]};
}

double PhysicsWorld::contact_force(int a, int b, std::size_t b_part) const {
  const auto it = impl_->part_forces.find({a, b, int(b_part)});
  return it == impl_->part_forces.end() ? 0.0 : it->second;
}

double PhysicsWorld::contact_force(int a, int b) const {
  const auto it = impl_->forces.find({std::min(a, b), std::max(a, b)});
  return it == impl_->forces.end() ? 0.0 : it->second;
}

void PhysicsWorld::step(int n) {
  ode_for_this_thread();
  for (int i = 0; i < n; ++i) {
    impl_->feedback.clear();
    impl_->feedback_pairs.clear();
    dSpaceCollide(impl_->space, impl_.get(), &Impl::near_callback);
    {
      const std::lock_guard<std::mutex> lock(ode_random_mutex());
      dRandSetSeed(impl_->random_seed);
      dWorldQuickStep(impl_->world, step_s_);
      impl_->random_seed = dRandGetSeed();
    }
    impl_->forces.clear();
    impl_->part_forces.clear();
    for (std::size_t k = 0; k < impl_->feedback.size(); ++k) {
      const dReal* f = impl_->feedback[k].f1;
      const double load = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
      const auto& t = impl_->feedback_pairs[k];
      impl_->forces[{std::min(t.body_a, t.body_b), std::max(t.body_a, t.body_b)}] += load;
      impl_->part_forces[{t.body_a, t.body_b, t.part_b}] += load;
      impl_->part_forces[{t.body_b, t.body_a, t.part_a}] += load;
    }
    dJointGroupEmpty(impl_->contacts);
    time_ += step_s_;
  }
}

}  // namespace aspectlab::sim
