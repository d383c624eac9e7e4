// The time integral of a signal sampled at the accepted steps, one step at a time: the
// trapezoid, refined where the samples lie inside one force law by the parabola through the
// last three (O(h^3) a step instead of O(h^2)). The adaptive schemes' long steps leave few
// samples on an impact, where the trapezoid's error would follow the step's square and so the
// square root of the tolerance (docs/CONTACT.md, "Between the samples").
#pragma once

#include <algorithm>

namespace hxtube {

// The parabola p = f1 + b u + a u^2 (u = t - t1) through the samples (t2, f2), (t1, f1), (t, f),
// t2 < t1 < t.
struct Parabola {
    double a, b;
};
inline Parabola parabola_through(double t2, double f2, double t1, double f1, double t, double f) {
    const double d1 = (f1 - f2) / (t1 - t2), d0 = (f - f1) / (t - t1);
    const double a = (d0 - d1) / (t - t2);
    return {a, d1 + a * (t1 - t2)};
}

// The integral over [t1, t] of the parabola: the trapezoid less its error -h^3 p''/12.
inline double parabola_step_integral(const Parabola& p, double h, double f1, double f) {
    return 0.5 * h * (f + f1) - p.a * h * h * h / 6.0;
}

class StepIntegral {
public:
    // The integral from the previous sample to (t, f), 0 for the first; `same_law`: the force
    // law has not changed since the previous sample.
    double add(double t, double f, bool same_law) {
        smooth_ = same_law ? std::min(smooth_ + 1, 2) : 0;
        double step = 0;
        if (count_ > 0) {
            const double h = t - t_[0];
            step = count_ == 2 && smooth_ == 2
                       ? parabola_step_integral(parabola_through(t_[1], f_[1], t_[0], f_[0], t, f), h, f_[0], f)
                       : 0.5 * h * (f + f_[0]);
        }
        count_ = std::min(count_ + 1, 2);
        t_[1] = t_[0]; f_[1] = f_[0];
        t_[0] = t; f_[0] = f;
        return step;
    }

private:
    double t_[2] = {0, 0}, f_[2] = {0, 0};  // the last two samples, newest first
    int count_ = 0, smooth_ = 0;  // samples so far (capped at 2); steps in the current law (at 2)
};

}  // namespace hxtube
