// Pinocchio's C++ on the robots of kinematics/benches/chains.rs, timed the
// way criterion times ours: one call per iteration over 4096 random
// configurations, ns per call, best of several rounds. Built and run by
// run.sh against the `pin` wheel; never a dependency of the crates.
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/multibody.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace pin = pinocchio;
using SE3 = pin::SE3;

static SE3 rx(double a) { return SE3(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(), Eigen::Vector3d::Zero()); }
static SE3 rz(double a) { return SE3(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero()); }
static SE3 tr(double x, double y, double z) { return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, y, z)); }

struct Row { double alpha, a, d; };

// Modified DH rows Rx(α) Tx(a) Rz(q) Tz(d): the joint's placement is
// Rx(α) Tx(a) Tz(d) (Rz and Tz commute), the joint a revolute about z.
static pin::Model chain(const std::vector<Row>& rows, const SE3& tool, pin::FrameIndex* frame) {
  pin::Model m;
  pin::JointIndex parent = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    SE3 placement = rx(rows[i].alpha) * tr(rows[i].a, 0, 0) * tr(0, 0, rows[i].d);
    parent = m.addJoint(parent, pin::JointModelRZ(), placement, "joint" + std::to_string(i + 1));
  }
  *frame = m.addFrame(pin::Frame("tool", parent, 0, tool, pin::OP_FRAME));
  return m;
}

template <class F>
static double time_ns(int n, F&& f) {
  double best = 1e300;
  for (int round = 0; round < 7; ++round) {
    const int reps = 200000;
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i) f(i & (n - 1));
    auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / reps);
  }
  return best;
}

static void run(const char* name, const pin::Model& model, pin::FrameIndex frame) {
  pin::Data data(model);
  const int n = 4096;
  std::vector<Eigen::VectorXd> q(n), v(n);
  unsigned long long s = 0x2545f4914f6cdd1dULL;
  auto next = [&] { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return double(s >> 11) / double(1ULL << 53) * 6.0 - 3.0; };
  for (int i = 0; i < n; ++i) {
    q[i].resize(model.nq); v[i].resize(model.nv);
    for (int k = 0; k < model.nq; ++k) q[i][k] = next();
    for (int k = 0; k < model.nv; ++k) v[i][k] = next();
  }
  pin::Data::Matrix6x J(6, model.nv), dJ(6, model.nv);
  volatile double sink = 0;
  double fk = time_ns(n, [&](int i) {
    pin::forwardKinematics(model, data, q[i]);
    pin::updateFramePlacement(model, data, frame);
    sink = sink + data.oMf[frame].translation()[0];
  });
  double jac = time_ns(n, [&](int i) {
    J.setZero();
    pin::computeFrameJacobian(model, data, q[i], frame, pin::LOCAL_WORLD_ALIGNED, J);
    sink = sink + J(0, 0);
  });
  double jdot = time_ns(n, [&](int i) {
    pin::computeJointJacobiansTimeVariation(model, data, q[i], v[i]);
    pin::updateFramePlacement(model, data, frame);
    dJ.setZero();
    pin::getFrameJacobianTimeVariation(model, data, frame, pin::LOCAL_WORLD_ALIGNED, dJ);
    sink = sink + dJ(0, 0);
  });
  // One pose printed for comparison with the chain! type's.
  Eigen::VectorXd q0(model.nq);
  for (int k = 0; k < model.nq; ++k) q0[k] = 0.1 * (k + 1);
  pin::forwardKinematics(model, data, q0);
  pin::updateFramePlacement(model, data, frame);
  auto p = data.oMf[frame].translation();
  std::printf("%s: forwardKinematics+updateFramePlacement %.0f ns, computeFrameJacobian %.0f ns, "
              "computeJointJacobiansTimeVariation+getFrameJacobianTimeVariation %.0f ns; "
              "tool at q=(0.1, 0.2, ...): %.15f %.15f %.15f\n",
              name, fk, jac, jdot, p[0], p[1], p[2]);
}

int main() {
  const double pi = 3.14159265358979323846;
  pin::FrameIndex fp, fu;
  // rtb's models.DH.Panda: modified DH, flange 0.107, hand Rz(-45°) then 0.1034.
  pin::Model panda = chain({{0, 0, 0.333}, {-pi / 2, 0, 0}, {pi / 2, 0, 0.316}, {pi / 2, 0.0825, 0},
                            {-pi / 2, -0.0825, 0.384}, {pi / 2, 0, 0}, {pi / 2, 0.088, 0}},
                           tr(0, 0, 0.107) * rz(-pi / 4) * tr(0, 0, 0.1034), &fp);
  // Craig's PUMA 560.
  pin::Model puma = chain({{0, 0, 0}, {-pi / 2, 0, 0}, {0, 0.4318, 0.15005}, {-pi / 2, 0.0203, 0.4318},
                           {pi / 2, 0, 0}, {-pi / 2, 0, 0}},
                          SE3::Identity(), &fu);
  run("panda", panda, fp);
  run("puma560", puma, fu);
}
