// The named cross-flow spectra: code_aster's three models at their defining points, the line
// load's normalisation and velocity scaling, the resultant of a correlated line load, and the
// config that builds them.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <numbers>

#include "hxtube/loads/cross_flow_spectrum.hpp"
#include "hxtube/loads/random_load.hpp"
#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;

namespace {

// d ln Phi / d ln f_r at f_r.
double slope(const CrossFlowSpectrum& s, double f_r) {
    const double h = 1e-4;
    return (std::log(s(f_r * std::exp(h))) - std::log(s(f_r * std::exp(-h)))) / (2 * h);
}

}  // namespace

TEST_CASE("cross-flow spectra: code_aster's models at their knees, slopes and Reynolds plateaus") {
    const CrossFlowSpectrum knee = CrossFlowSpectrum::knee_model();  // 1.5e-3 / (1 + (f_r / 0.1)^2.7)
    CHECK(knee(0.1) == test::approx(0.75e-3));
    CHECK(knee(1e-6) == test::approx(1.5e-3).epsilon(1e-9));
    CHECK(slope(knee, 100.0) == test::approx(-2.7).epsilon(1e-6));

    // Two power laws, continuous at f_r = 0.2 with code_aster's coefficients (5e-3 / 4e-5 = 0.2^-3).
    const CrossFlowSpectrum two = CrossFlowSpectrum::two_slopes_model();
    CHECK(two(0.2 * (1 - 1e-12)) == test::approx(two(0.2 * (1 + 1e-12))).epsilon(1e-9));
    CHECK(slope(two, 0.05) == test::approx(-0.5).epsilon(1e-6));
    CHECK(slope(two, 2.0) == test::approx(-3.5).epsilon(1e-6));

    // Model 1: a resonance-like peak at f_r = 0.2 of height Phi0 / (4 eps^2), Phi0 by Reynolds
    // number: 2.1808 (1.3e-4) up to 1.5e4, 38.6075 (1.3e-4) from 5e4, the polynomial between
    // joining both plateaus (the lower within 2e-5: its coefficients have four digits).
    CHECK(CrossFlowSpectrum::reynolds_model(1e4)(0.2) == test::approx(2.1808 * 1.3e-4 / (4 * 0.49)));
    CHECK(CrossFlowSpectrum::reynolds_model(1e5)(0.2) == test::approx(38.6075 * 1.3e-4 / (4 * 0.36)));
    CHECK(CrossFlowSpectrum::reynolds_model(1.5e4 * (1 + 1e-9)).phi0 == test::approx(2.1808 * 1.3e-4).epsilon(2e-5));
    CHECK(CrossFlowSpectrum::reynolds_model(5e4).phi0 == test::approx(38.6075 * 1.3e-4).epsilon(1e-5));
    CHECK(CrossFlowSpectrum::reynolds_model(4e4).eps == 0.3);
    CHECK(slope(CrossFlowSpectrum::reynolds_model(1e4), 200.0) == test::approx(-3.0).epsilon(1e-4));
}

TEST_CASE("cross-flow line load: variance 2 (rho V^2 D / 2)^2 times the integral of Phi, rising as V^4") {
    CrossFlow flow;  // the knee model, water, 15.88 mm
    flow.gap_velocity_m_per_s = 2.0;
    const double D = flow.tube_diameter_m, V = flow.gap_velocity_m_per_s;
    // The band f_r 1e-7 .. 1e5: what lies outside is below 1e-7 of the integral.
    const double f_lo = 1e-7 * V / D, f_hi = 1e5 * V / D;
    const ForcePsd psd = line_load_table(flow, f_lo, f_hi);
    const double q = 0.5 * 1000 * V * V * D;
    // The integral of Phi0 / (1 + (x / a)^b) over x > 0: Phi0 a (pi / b) / sin(pi / b).
    const double a = 0.1, b = 2.7, integral = 1.5e-3 * a * (std::numbers::pi / b) / std::sin(std::numbers::pi / b);
    CHECK(psd.variance() == test::approx(2 * q * q * integral).epsilon(1e-4));
    // At twice the velocity the same table in reduced frequency carries 16 times the variance.
    CrossFlow fast = flow;
    fast.gap_velocity_m_per_s = 2 * V;
    CHECK(line_load_table(fast, 2 * f_lo, 2 * f_hi).variance() == test::approx(16 * psd.variance()).epsilon(1e-9));
    // At one frequency the density goes as V^3 Phi(f D / V).
    CHECK(fast.line_load_psd(50.0) == test::approx(8 * flow.line_load_psd(25.0)).epsilon(1e-12));

    // The table is every model within 1e-3 between its points.
    for (const CrossFlowSpectrum& s : {CrossFlowSpectrum::knee_model(), CrossFlowSpectrum::two_slopes_model(),
                                       CrossFlowSpectrum::reynolds_model(1e4), CrossFlowSpectrum::reynolds_model(4e4)}) {
        flow.spectrum = s;
        const ForcePsd t = line_load_table(flow, 1.0, 1000.0);
        double worst = 0;
        for (std::size_t i = 0; i + 1 < t.frequency_Hz.size(); ++i) {
            const double f = std::sqrt(t.frequency_Hz[i] * t.frequency_Hz[i + 1]);
            worst = std::max(worst, std::abs(t(f) / flow.line_load_psd(f) - 1));
        }
        CAPTURE(static_cast<int>(s.model));
        CHECK(worst < 1e-3);
        CHECK(t.frequency_Hz.front() == 1.0);
        CHECK(t.frequency_Hz.back() == 1000.0);
    }
}

TEST_CASE("a correlated line load's resultant: L^2 coherent, 2 lambda L independent, the fe span's lumped sum converging to it") {
    CHECK(correlated_length_squared(0.5, 1e9) == test::approx(0.25).epsilon(1e-9));
    CHECK(correlated_length_squared(0.5, 1e-6) == test::approx(2 * 1e-6 * 0.5).epsilon(1e-5));
    // Either side of where the closed form hands over to its series, both forms agree.
    for (const double u : {0.999e-3, 1.001e-3}) {
        CHECK(correlated_length_squared(u, 1.0) == test::approx(2 * (u - 1 + std::exp(-u))).epsilon(1e-8));
        CHECK(correlated_length_squared(u, 1.0) == test::approx(2 * u * u * (0.5 - u / 6 + u * u / 24)).epsilon(1e-9));
    }
    // The fe tube's lumped span load sums to the same double integral, at second order in the
    // node spacing (2.7e-5 off at 2 mm, 1.1e-4 at 4 mm).
    auto lumped_error = [](int elements) {
        BeamModel beam;  // 0.6 m
        beam.elements = elements;
        RandomForceSpec f;
        f.psd = {{20.0, 200.0}, {1.0, 1.0}};
        const RandomLoad l = span_load(beam, f, 0.0, 0.6, 0.1);
        return (l.mix * l.mix.transpose()).sum() / correlated_length_squared(0.6, 0.1) - 1;
    };
    const double coarse = lumped_error(150), fine = lumped_error(300);
    CHECK(std::abs(fine) < 5e-5);
    CHECK(coarse / fine == test::approx(4.0).epsilon(0.05));
}

TEST_CASE("cross-flow config: the PSD from the flow, the tube's diameter and the fluid; errors at the offending key") {
    nlohmann::json j = {
        {"excitation", {{{"type", "random"}, {"direction", "yz"}, {"loaded_length_m", 0.5}, {"correlation_length_m", 0.054},
                         {"cross_flow", {{"spectrum", "code_aster_long_cor_2"}, {"gap_velocity_m_per_s", 2.0},
                                         {"band_Hz", {5.0, 300.0}}}}}}}};
    const std::vector<RandomForceSpec> forces = test::random_force_specs(parse_run_config(j).spec);
    REQUIRE(forces.size() == 2);
    CrossFlow flow;
    flow.gap_velocity_m_per_s = 2.0;
    flow.tube_diameter_m = 15.9e-3 - 2 * 0.19e-3;  // the default hole less the clearance on each side
    const double J = correlated_length_squared(0.5, 0.054);
    for (const double f : {5.0, 300.0})  // table points: exact; between them, the table's accuracy
        CHECK(forces[0].psd(f) == test::approx(J * flow.line_load_psd(f)).epsilon(1e-12));
    CHECK(forces[0].psd(50.0) == test::approx(J * flow.line_load_psd(50.0)).epsilon(1e-4));
    CHECK(forces[0].psd(4.9) == 0.0);
    CHECK(forces[1].psd(120.0) == test::approx(forces[0].psd(120.0)));

    // Model 1 from the Reynolds number of the flow: V D rho / mu, here 2 m/s, 15.52 mm, water: 3.1e4.
    j["excitation"][0]["cross_flow"]["spectrum"] = "code_aster_long_cor_1";
    flow.spectrum = CrossFlowSpectrum::reynolds_model(2.0 * flow.tube_diameter_m * 1000 / 1e-3);
    CHECK(test::random_force_specs(parse_run_config(j).spec)[0].psd(300.0) == test::approx(J * flow.line_load_psd(300.0)).epsilon(1e-12));
    CHECK(test::config_error_path([&] { auto k = j; k["excitation"][0]["cross_flow"]["phi0"] = 1e-3; return k; }())
          == "/excitation/0/cross_flow/phi0");  // model 1's coefficients are its own

    // The fe tube: the line load over a span, the section's diameter.
    nlohmann::json fe = {{"tube", {{"model", "fe"}}}, {"supports", {{{"node", 10}}}},
                         {"excitation", {{{"type", "random"}, {"span_m", {0.1, 0.5}}, {"correlation_length_m", 0.05},
                                          {"cross_flow", {{"gap_velocity_m_per_s", 3.0}, {"band_Hz", {5.0, 300.0}},
                                                          {"spectrum", "code_aster_long_cor_3"}, {"beta_high", 3.0}}}}}}};
    const RunSpec sf = parse_run_config(fe).spec;
    REQUIRE(test::random_force_specs(sf).size() == 1);
    CrossFlow line;
    line.spectrum = CrossFlowSpectrum::two_slopes_model();
    line.spectrum.beta_high = 3.0;
    line.gap_velocity_m_per_s = 3.0;  // the section's 15.88 mm
    CHECK(test::random_force_specs(sf)[0].psd(100.0) == test::approx(line.line_load_psd(100.0)).epsilon(1e-12));

    auto with = [](nlohmann::json k, const std::string& pointer, const nlohmann::json& v) {
        const nlohmann::json::json_pointer p(pointer);
        if (v.is_null()) k[p.parent_pointer()].erase(p.back());
        else k[p] = v;
        return k;
    };
    CHECK(test::config_error_path(j) == "(none)");
    CHECK(test::config_error_path(with(j, "/excitation/0/psd", {{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}}))
          == "/excitation/0/cross_flow");
    CHECK(test::config_error_path(with(j, "/excitation/0/cross_flow/gap_velocity_m_per_s", nullptr))
          == "/excitation/0/cross_flow/gap_velocity_m_per_s");
    CHECK(test::config_error_path(with(j, "/excitation/0/cross_flow/band_Hz", {300.0, 5.0})) == "/excitation/0/cross_flow/band_Hz");
    CHECK(test::config_error_path(with(j, "/excitation/0/cross_flow/spectrum", "pettigrew")) == "/excitation/0/cross_flow/spectrum");
    CHECK(test::config_error_path(with(j, "/excitation/0/loaded_length_m", nullptr)) == "/excitation/0/loaded_length_m");
    CHECK(test::config_error_path(with(j, "/fluid", {{"density_kg_per_m3", 0.0}})) == "/excitation/0/cross_flow/spectrum");
    CHECK(test::config_error_path(with(fe, "/excitation/0/span_m", nullptr)) == "/excitation/0/span_m");
    nlohmann::json table = {{"excitation", {{{"type", "random"}, {"loaded_length_m", 0.5},
                                             {"psd", {{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}}}}}}};
    CHECK(test::config_error_path(table) == "/excitation/0/loaded_length_m");  // a table is the force itself
}
