#pragma once
// Small fixtures for the control-block tests: build a block from its TOML
// params through the registry (as a scenario would), wire a few blocks into
// a diagram and run it with the real Simulation, and check bad-input
// messages.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "app/all_blocks.h"
#include "sim/block_registry.h"
#include "sim/config.h"
#include "sim/diagram.h"
#include "sim/input_error.h"
#include "sim/simulation.h"

namespace pheagle::test {

// y = f(t), evaluated at every stage time: an exact continuous input.
// Test-only (the real sources live in sources/ and belong to their owner).
class FunctionSource final : public Block {
 public:
  FunctionSource(std::string name, std::function<double(double)> f, int size = 1)
      : Block("test_function", std::move(name)), f_(std::move(f)), n_(size) {
    y_ = declare_output("y", n_, "", false, "f(t)");
  }
  void calc_state_outputs(const BlockContext& c) const override {
    for (int i = 0; i < n_; ++i) c.out(y_)[i] = f_(c.t_s()) * (i + 1);
  }

 private:
  std::function<double(double)> f_;
  int n_;
  OutputPort y_;
};

inline std::unique_ptr<Block> make_block(const std::string& type, const std::string& name,
                                         const std::string& toml, double dt_s = 0.01) {
  const BlockType* t = all_blocks().find(type);
  if (!t) throw std::runtime_error("no block type " + type);
  Config c = Config::parse(toml, "test.toml");
  LoadContext load;
  load.dt_s = dt_s;
  auto b = t->make(name, c, load);
  c.check_all_used();
  return b;
}

// The message of the InputError that building `type` from `toml` throws,
// or "" when it builds.
inline std::string load_error(const std::string& type, const std::string& toml,
                              double dt_s = 0.01) {
  try {
    make_block(type, "b", toml, dt_s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A bad-input check: the message names the file and line, the key, what was
// expected and what was found.
#define EXPECT_LOAD_ERROR(type, toml, line, key, expected, found)                  \
  do {                                                                             \
    const std::string msg_ = ::pheagle::test::load_error(type, toml);              \
    EXPECT_NE(msg_.find("test.toml:" + std::to_string(line)), std::string::npos)   \
        << msg_;                                                                   \
    EXPECT_NE(msg_.find(key), std::string::npos) << msg_;                          \
    EXPECT_NE(msg_.find(expected), std::string::npos) << msg_;                     \
    EXPECT_NE(msg_.find(found), std::string::npos) << msg_;                        \
  } while (0)

struct Rig {
  explicit Rig(double dt = 0.01) : dt_s(dt) {}
  Block& add(const std::string& type, const std::string& name, const std::string& toml) {
    return builder.add(make_block(type, name, toml, dt_s));
  }
  Block& add(std::unique_ptr<Block> b) { return builder.add(std::move(b)); }
  Block& source(const std::string& name, std::function<double(double)> f, int size = 1) {
    return builder.add(std::make_unique<FunctionSource>(name, std::move(f), size));
  }
  void connect(const std::string& block, const std::string& input, const std::string& signal) {
    builder.connect(block, input, signal);
  }
  Simulation& build(SolverKind kind = SolverKind::rk4) {
    sim = std::make_unique<Simulation>(builder.build(dt_s), kind);
    sim->initialize();
    return *sim;
  }
  double y(const std::string& signal, int i = 0) const { return sim->signal(signal).data[i]; }
  void set(const std::string& block, const std::string& param, std::vector<double> v) {
    sim->set_param(block, param, v);
    sim->reevaluate();
  }

  double dt_s;
  DiagramBuilder builder;
  std::unique_ptr<Simulation> sim;
};

}  // namespace pheagle::test
