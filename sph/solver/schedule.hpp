// When a run advances its clock and writes its outputs (SPHysics's main-loop bookkeeping:
// grab_P, ngrab, grab_E), as one object.
//
// Two clocks. The physical one advances time by the step just taken and writes a snapshot
// at every multiple of output_interval after first_output (times a long step passes over are
// skipped, not written late). The SPHysics clock reproduces the original exactly, with its
// quirks: it advances time by the *new* step, decides at the start of a step whether the
// state after it is written, writes ENERGY rows on its own counter, and (see
// breakdown_checks.hpp) deactivates particles that leave instead of stopping. Its clock is
// REAL*4, as the original's time, dt, tmax, out, trec_ini and grab_E are (implicit typing):
// the time is summed, compared and tested against the end in single precision, so that
// after 400 fixed steps of 5e-5 it reads 0.020000052 as the original's does, not the
// 0.0199999995 of a double sum (which wrote every snapshot a step late and ran one step more).
#pragma once

#include "sph/io/params.hpp"

#include <algorithm>
#include <cmath>

namespace intusph {

class OutputSchedule {
public:
  OutputSchedule(const Params::Time& time, bool sphysics_clock)
      : first_(time.first_output), interval_(time.output_interval),
        sphysics_clock_(sphysics_clock) {}

  bool sphysics_clock() const { return sphysics_clock_; }

  // Called before each step, at the step's start time.
  void begin_step(double time) {
    if (sphysics_clock_) { // (time-trec_ini)-out*ngrab.ge.out, in REAL*4
      const float t = static_cast<float>(time), first = static_cast<float>(first_),
                  out = static_cast<float>(interval_);
      sphysics_output_due_ = (t - first) - out * static_cast<float>(snapshots_) >= out;
    } else {
      sphysics_output_due_ = (time - first_) - interval_ * snapshots_ >= interval_;
    }
  }

  // Whether the run goes on at `time` (do while (time.lt.tmax) under the SPHysics clock).
  bool before_end(double time, double end) const {
    return sphysics_clock_ ? static_cast<float>(time) < static_cast<float>(end) : time < end;
  }

  // After the step: the clock moves on; dt becomes the next step's.
  void advance(double& time, double& dt, double dt_used, double next_dt) const {
    if (sphysics_clock_) {
      dt = next_dt;
      // SPHysics advances the clock by the new step, time=time+dt in REAL*4.
      time = static_cast<double>(static_cast<float>(time) + static_cast<float>(dt));
    } else {
      time += dt_used;
      dt = next_dt;
    }
  }

  // Whether a snapshot is due at `time` (after advance); if so, counts it: index() is then
  // the snapshot's number.
  bool snapshot_due(double time) {
    const bool due = sphysics_clock_ ? sphysics_output_due_ : passed(time, snapshots_ + 1);
    if (!due) return false;
    ++snapshots_;
    // A step past millions of output times (a corrupt or extreme time step) jumps, rather
    // than counting.
    if (!sphysics_clock_) {
      const double count = (time - first_) / interval_;
      if (count - snapshots_ > 1e6)
        snapshots_ = static_cast<int>(std::min(std::floor(count), 2.0e9));
      else
        while (passed(time, snapshots_ + 1))
          ++snapshots_;
    }
    return true;
  }

  // SPHysics's ENERGY rows: one when the energy counter has passed output_interval (and at
  // the first output time), counted in the new dt.
  bool energy_row_due(double time, double dt) {
    // grab_E, time and trec_ini are REAL*4 under the SPHysics clock (a sum of two floats
    // rounded once from double is the float sum).
    const auto real = [&](double v) {
      return sphysics_clock_ ? static_cast<double>(static_cast<float>(v)) : v;
    };
    if (real(energy_clock_) > real(interval_) || real(time) == real(first_)) {
      energy_clock_ = 0;
      return true;
    }
    energy_clock_ = real(real(energy_clock_) + real(dt));
    return false;
  }

  int index() const { return snapshots_; }

  // For the checkpoint.
  int snapshots() const { return snapshots_; }
  double energy_clock() const { return energy_clock_; }
  void restore(int snapshots, double energy_clock) {
    snapshots_ = snapshots, energy_clock_ = energy_clock;
  }

private:
  bool passed(double time, int k) const {
    return time >= first_ + k * interval_ - 1e-9 * interval_;
  }

  double first_, interval_;
  bool sphysics_clock_;
  bool sphysics_output_due_ = false;
  int snapshots_ = 0;       // ngrab
  double energy_clock_ = 0; // grab_E
};

} // namespace intusph
