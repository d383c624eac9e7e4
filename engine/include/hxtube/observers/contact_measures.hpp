// What the observers count as contact, contact time and wear work: one definition for the
// transient metrics (impact_metrics) and the random response's batches.
#pragma once

#include "hxtube/physics/support.hpp"

namespace hxtube {

// A contact is an interval of compressive solid force. The zone label alone would also count
// the moments after separation when suction holds the wall at exactly hx = hr + hs, where the
// two wall balances agree to rounding and the label flickers with no force change.
inline bool in_contact(const SupportEval& s) { return s.zone != Zone::fluid && s.Fn_contact < 0; }

// The compressive contact force (N), zero out of contact.
inline double contact_force_N(const SupportEval& s) { return in_contact(s) ? -s.Fn_contact : 0.0; }

// The wear work rate (W, Archard's): the contact force times the sliding speed.
inline double wear_power_W(const SupportEval& s) { return in_contact(s) ? -s.Fn_contact * s.v_slip : 0.0; }

// What the observers' refinements between samples need to stay the same (StepIntegral,
// SampledSignal): the force law in force (Support::mode), the zone (with the paper's frozen
// tangential film Ft jumps where full contact begins) and sticking.
struct ForceLaw {
    unsigned mode = 0;
    Zone zone = Zone::fluid;
    bool stick = false;
    bool operator==(const ForceLaw&) const = default;
};
inline ForceLaw force_law(const SupportEval& s) { return {s.mode, s.zone, s.stick}; }

// The time in contact over a step of length h between two samples: all of it, none, or half
// where the contact begins or ends inside it.
inline double contact_time_s(bool before, bool after, double h) {
    if (before && after) return h;
    return before != after ? 0.5 * h : 0.0;
}

}  // namespace hxtube
