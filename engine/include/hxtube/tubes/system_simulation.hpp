// A TubeSimulation over any System (the concept of docs/ARCHITECTURE.md): the run's integrator
// and trajectory; a model says only how its supports look at a sample (`view`).
#pragma once

#include <array>

#include "hxtube/core/invariant.hpp"
#include "hxtube/physics/support.hpp"
#include "hxtube/time/integrator.hpp"
#include "hxtube/tubes/tube_model.hpp"

namespace hxtube {

template <class System>
class SystemSimulation : public TubeSimulation {
public:
    using SampleT = Sample<typename System::State, typename System::Evaluation>;

    SystemSimulation(System sys, const typename System::State& x0, const IntegrationParams& p, int supports)
        : sys_(std::move(sys)),
          integrator_(make_integrator(sys_, p, p.dt_s)),
          tr_(start_trajectory(sys_, x0, 0.0, p.initial_wall)),
          supports_(static_cast<std::size_t>(supports)) {
        HXTUBE_INVARIANT(supports >= 0 && supports <= kMaxSupports, "no more supports than kMaxSupports");
    }
    // The integrator refers to the system it was made for.
    SystemSimulation(const SystemSimulation&) = delete;
    SystemSimulation& operator=(const SystemSimulation&) = delete;

    double t() const override { return tr_.t; }
    void observe_start(const TubeObserver& observe) override { observe(sample(SampleT{tr_.t, 0.0, tr_.x, tr_.ev})); }
    IntegrateResult advance_to(double t1, const TubeObserver& observe) override {
        return integrator_.advance_to(sys_, tr_, t1, [&](const SampleT& sm) { observe(sample(sm)); });
    }
    const System& system() const { return sys_; }

protected:
    // The supports at a sample, written into `out` (one entry per support).
    virtual void view(const SampleT& sm, std::span<SupportState> out) = 0;

private:
    TubeSample sample(const SampleT& sm) {
        const std::span<SupportState> s(states_.data(), supports_);
        view(sm, s);
        return {sm.t, sm.dt, s};
    }
    System sys_;
    Integrator<System> integrator_;
    Trajectory<System> tr_;
    std::size_t supports_;
    std::array<SupportState, kMaxSupports> states_{};
};

}  // namespace hxtube
