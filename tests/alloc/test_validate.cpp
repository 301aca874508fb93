// validate() and bad requests: every allocator refuses them with a message naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "alloc/allocator.hpp"
#include "alloc/mpc_allocators.hpp"
#include "alloc/mpc_model.hpp"
#include "alloc_test_util.hpp"

namespace tva {
namespace {

const char* const kAllocators[] = {"none", "sca", "mpc_golden", "mpc_exact"};

// Field name (as in the message) and a pointer into the request.
std::vector<std::pair<std::string, double*>> all_fields(AllocRequest& r) {
  std::vector<std::pair<std::string, double*>> f;
  for (int i = 0; i < kWheels; ++i) f.push_back({std::string("kappa[") + kWheelNames[i] + "]", &r.kappa[i]});
  for (int i = 0; i < kWheels; ++i) f.push_back({std::string("fz[") + kWheelNames[i] + "]", &r.fz[i]});
  f.push_back({"mu", &r.mu});
  f.push_back({"v", &r.v});
  f.push_back({"mz_ref", &r.mz_ref});
  f.push_back({"tt", &r.tt});
  for (int i = 0; i < kWheels; ++i) f.push_back({std::string("t_prev[") + kWheelNames[i] + "]", &r.t_prev[i]});
  return f;
}

void expect_rejected(const AllocRequest& r, const std::string& field) {
  const VehicleParams p;
  try {
    validate(r, p);
    ADD_FAILURE() << "validate accepted a request with bad " << field;
  } catch (const BadRequest& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
        << "message '" << e.what() << "' does not name " << field;
  }
  for (const char* name : kAllocators) {
    auto a = make_allocator(name, p);
    AllocResponse out;
    out.tc = {-7.0, -7.0, -7.0, -7.0};
    EXPECT_THROW(out = a->allocate(r), BadRequest) << name << " " << field;
    // No torque returned: the response was never assigned.
    EXPECT_EQ(out.tc[0], -7.0) << name;
  }
}

TEST(Validate, NominalRequestAccepted) {
  const VehicleParams p;
  EXPECT_NO_THROW(validate(test::nominal_request(p), p));
}

TEST(Validate, NonFiniteInEveryField) {
  const VehicleParams p;
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    AllocRequest base = test::nominal_request(p);
    const std::size_t n = all_fields(base).size();
    ASSERT_EQ(n, 16u);
    for (std::size_t k = 0; k < n; ++k) {
      AllocRequest r = test::nominal_request(p);
      auto f = all_fields(r);
      *f[k].second = bad;
      expect_rejected(r, f[k].first);
    }
  }
}

TEST(Validate, SpeedMustBePositive) {
  const VehicleParams p;
  for (double v : {0.0, -0.0, -1.0, -1e-300}) {
    AllocRequest r = test::nominal_request(p);
    r.v = v;
    expect_rejected(r, "v");
  }
  AllocRequest r = test::nominal_request(p);
  r.v = 1e-3;  // below kModelMinSpeed: accepted, the model runs at kModelMinSpeed
  EXPECT_NO_THROW(validate(r, p));
}

TEST(Validate, LoadRange) {
  const VehicleParams p;
  const double fz_max = kRequestMaxLoadFactor * test::heaviest_static_load(p);
  for (int i = 0; i < kWheels; ++i) {
    for (double fz : {-1.0, -1e-9, fz_max * (1 + 1e-12), 1e9}) {
      AllocRequest r = test::nominal_request(p);
      r.fz[i] = fz;
      expect_rejected(r, std::string("fz[") + kWheelNames[i] + "]");
    }
    for (double fz : {0.0, fz_max}) {
      AllocRequest r = test::nominal_request(p);
      r.fz[i] = fz;
      EXPECT_NO_THROW(validate(r, p)) << fz;
    }
  }
}

TEST(Validate, FrictionRange) {
  const VehicleParams p;
  for (double mu : {0.0, -0.3, kRequestMuMax + 1e-9, 5.0}) {
    AllocRequest r = test::nominal_request(p);
    r.mu = mu;
    expect_rejected(r, "mu");
  }
  for (double mu : {1e-6, kRequestMuMax}) {
    AllocRequest r = test::nominal_request(p);
    r.mu = mu;
    EXPECT_NO_THROW(validate(r, p));
  }
}

// A spinning wheel is a state of the car: any finite slip is a valid request, and every
// allocator answers it within the box and with the sum.
TEST(Validate, AnyFiniteSlipAccepted) {
  const VehicleParams p;
  for (int i = 0; i < kWheels; ++i) {
    for (double k : {kRequestKappaSat, -kRequestKappaSat, 5.03, -7.5, 1e6, -1e300}) {
      AllocRequest r = test::nominal_request(p);
      r.kappa[i] = k;
      EXPECT_NO_THROW(validate(r, p)) << "kappa[" << kWheelNames[i] << "] = " << k;
      for (const char* name : {"none", "sca", "mpc_golden", "mpc_exact"}) {
        auto a = make_allocator(name, p);
        const AllocResponse resp = a->allocate(r);
        double sum = 0.0;
        for (double t : resp.tc) {
          EXPECT_LE(std::abs(t), p.te_max + 1e-9) << name;
          sum += t;
        }
        EXPECT_NEAR(sum, clamp_total(r.tt, p).tt, 1e-6) << name << " kappa " << k;
      }
    }
  }
}

// The models see the measured slip saturated to +-kRequestKappaSat: beyond it the request
// gives the same model as at the bound.
TEST(Validate, SlipSaturatedByTheModel) {
  const VehicleParams p;
  AllocRequest a = test::nominal_request(p), b = a;
  a.kappa = {0.4, -3.0, kRequestKappaSat, 1e9};
  b.kappa = {kRequestKappaSat, -kRequestKappaSat, kRequestKappaSat, kRequestKappaSat};
  const MpcModel ma(a, p), mb(b, p);
  for (int i = 0; i < kWheels; ++i) {
    EXPECT_EQ(ma.kappa0()[i], mb.kappa0()[i]);
    EXPECT_EQ(ma.phi()[i], mb.phi()[i]);
    EXPECT_EQ(ma.gamma()[i], mb.gamma()[i]);
    EXPECT_EQ(ma.ck()[i], mb.ck()[i]);
  }
  const Plan u = hold({100.0, 200.0, 150.0, 50.0});
  EXPECT_EQ(ma.cost(u), mb.cost(u));
}

TEST(Validate, AnyFiniteTotalYawAndPreviousTorqueAccepted) {
  const VehicleParams p;
  AllocRequest r = test::nominal_request(p);
  r.tt = 1e12;
  r.mz_ref = -1e12;
  r.t_prev = {1e9, -1e9, 0.0, 5e3};
  EXPECT_NO_THROW(validate(r, p));
}

TEST(Validate, MessageGivesTheValue) {
  const VehicleParams p;
  AllocRequest r = test::nominal_request(p);
  r.mu = 2.5;
  try {
    validate(r, p);
    FAIL();
  } catch (const BadRequest& e) {
    EXPECT_NE(std::string(e.what()).find("2.5"), std::string::npos) << e.what();
  }
}

TEST(Validate, BadRequestLeavesPsoStateUntouched) {
  // A refused request must not advance the random streams or change the warm start: the
  // sequence good, bad, good gives the same answers as good, good.
  const VehicleParams p;
  const auto reqs = test::stress_requests(3, 77, p);
  MpcGoldenAllocator a(p), b(p);
  AllocRequest bad = reqs[0];
  bad.v = std::nan("");
  const AllocResponse a0 = a.allocate(reqs[0]);
  EXPECT_THROW(a.allocate(bad), BadRequest);
  const AllocResponse a1 = a.allocate(reqs[1]);
  const AllocResponse b0 = b.allocate(reqs[0]);
  const AllocResponse b1 = b.allocate(reqs[1]);
  EXPECT_EQ(a0.tc, b0.tc);
  EXPECT_EQ(a1.tc, b1.tc);
}

TEST(Factory, KnownAndUnknownNames) {
  const VehicleParams p;
  for (const char* name : kAllocators) EXPECT_EQ(make_allocator(name, p)->name(), name);
  try {
    make_allocator("mpc", p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'mpc'"), std::string::npos);
    EXPECT_NE(m.find("mpc_golden"), std::string::npos);
  }
}

}  // namespace
}  // namespace tva
