// The environment interface the learners see: fixed-size observation and action vectors,
// episodes that end by termination (no bootstrapping) or truncation (time limit).
#pragma once

namespace cassie_irl::env {

struct StepResult {
  double reward = 0.0;
  bool terminated = false;  // fell / failed: the value of the next state is not bootstrapped
  bool truncated = false;   // time limit
};

class Env {
 public:
  virtual ~Env() = default;
  virtual int obsDim() const = 0;
  virtual int actDim() const = 0;
  // action units per unit of policy output: the policy's tanh output in [-1, 1] times this
  virtual double actionScale(int i) const = 0;
  // starts an episode; writes the first observation
  virtual void reset(double* obs) = 0;
  // applies an action (env units, actDim values) for one control period; writes the next
  // observation. Throws InvalidArgument, before changing anything, on a non-finite action.
  virtual StepResult step(const double* action, double* obs) = 0;
};

}  // namespace cassie_irl::env
