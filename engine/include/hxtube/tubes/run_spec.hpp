// Everything one run of one tube needs: its model, supports, fluid, loads and numerics.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>

#include "hxtube/core/parameters.hpp"
#include "hxtube/loads/flow.hpp"
#include "hxtube/loads/load.hpp"
#include "hxtube/observers/response_spectrum.hpp"
#include "hxtube/physics/support.hpp"
#include "hxtube/time/scheme.hpp"
#include "hxtube/tubes/tube_model.hpp"

namespace hxtube {

struct RunSpec {
    TubeSpec tube;          // the 2-DOF, 6-DOF or finite-element tube (or a plug-in's)
    SupportParams support;  // a lumped tube's support; the fe tube's supports' common block
    FluidParams fluid;
    FilmParams film;
    Eigen::Vector4d initial = Eigen::Vector4d::Zero();  // the support node's y, z (m), vy, vz (m/s)
    Loads loads;            // in the config's order; random ones realised when the system is made
    std::shared_ptr<const Flow> flow;  // the cross flow (null: none); its forces are in `loads`
    IntegrationParams integration;
    double metrics_window_start_s = 0;
    double reversal_min_eccentricity = 0.5;
    bool keep_history = true;
    std::int64_t history_every = 10;
    // The support nodes' displacement PSD over the metrics window, if asked; the impact-force
    // histogram's bins.
    std::optional<SpectrumOptions> spectrum;
    int impact_force_bins = 20;
    SupportSkips skips;  // on; off only to measure them (`hxtube bench skips`)
};

// The support a lumped tube's system is made with, under the scheme's inertia and wall rate.
Support make_support(const RunSpec& spec);

}  // namespace hxtube
