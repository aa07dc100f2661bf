#include "sim/physics_world.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include <ode/ode.h>

namespace aspectlab::sim {
namespace {

void init_ode_once() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

}  // namespace

struct PhysicsWorld::Impl {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  std::vector<std::pair<dBodyID, double>> boxes;  // body, friction
  double step_s = 0.002;

  // The table's coefficient is 1, so a contact takes the box's own.
  double friction(dGeomID g) const {
    dBodyID b = dGeomGetBody(g);
    if (!b) return 1.0;
    return boxes[reinterpret_cast<std::size_t>(dBodyGetData(b))].second;
  }

  static void near_callback(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<Impl*>(data);
    constexpr int kMax = 8;
    dContact c[kMax];
    const int n = dCollide(a, b, kMax, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      // Coulomb friction as a coefficient (dContactApprox1), soft to stop jitter (notes).
      c[i].surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
      c[i].surface.mu = std::min(self->friction(a), self->friction(b));
      c[i].surface.soft_cfm = 1e-5;
      c[i].surface.soft_erp = 0.2;
      dJointID j = dJointCreateContact(self->world, self->contacts, &c[i]);
      dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
    }
  }
};

PhysicsWorld::PhysicsWorld(std::uint64_t seed, double step_s) : impl_(std::make_unique<Impl>()) {
  init_ode_once();
  dRandSetSeed(static_cast<unsigned long>(seed));  // quickStep's global generator (notes)
  impl_->step_s = step_s;
  impl_->world = dWorldCreate();
  dWorldSetGravity(impl_->world, 0, 0, -9.81);
  dWorldSetContactSurfaceLayer(impl_->world, 0.001);
  impl_->space = dHashSpaceCreate(nullptr);
  impl_->contacts = dJointGroupCreate(0);
  dCreatePlane(impl_->space, 0, 0, 1, 0);  // the table top at z = 0
}

PhysicsWorld::~PhysicsWorld() {
  dJointGroupDestroy(impl_->contacts);
  dSpaceDestroy(impl_->space);
  dWorldDestroy(impl_->world);
}

int PhysicsWorld::add_box(const BoxSpec& s) {
  dBodyID body = dBodyCreate(impl_->world);
  dMass m;
  dMassSetBoxTotal(&m, s.mass, s.size, s.size, s.size);
  dBodySetMass(body, &m);
  dBodySetPosition(body, s.position[0], s.position[1], s.position[2]);
  dBodySetData(body, reinterpret_cast<void*>(impl_->boxes.size()));
  dGeomID g = dCreateBox(impl_->space, s.size, s.size, s.size);
  dGeomSetBody(g, body);
  impl_->boxes.emplace_back(body, s.friction);
  return int(impl_->boxes.size()) - 1;
}

void PhysicsWorld::step(int n) {
  for (int i = 0; i < n; ++i) {
    dSpaceCollide(impl_->space, impl_.get(), &Impl::near_callback);
    dWorldQuickStep(impl_->world, impl_->step_s);
    dJointGroupEmpty(impl_->contacts);
  }
}

BoxPose PhysicsWorld::pose(int box) const {
  dBodyID b = impl_->boxes.at(std::size_t(box)).first;
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  return {{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
}

double PhysicsWorld::speed(int box) const {
  const dReal* v = dBodyGetLinearVel(impl_->boxes.at(std::size_t(box)).first);
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

}  // namespace aspectlab::sim
