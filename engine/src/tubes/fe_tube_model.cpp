#include "hxtube/tubes/fe_tube_model.hpp"

#include "hxtube/tubes/model_outputs.hpp"
#include "hxtube/tubes/run_spec.hpp"
#include "hxtube/tubes/system_simulation.hpp"

namespace hxtube {

namespace {

class FeTubeSimulation final : public SystemSimulation<FeTube> {
public:
    FeTubeSimulation(FeTube sys, const FeTube::State& x0, const RunSpec& run, const FeTubeSpec& spec)
        : SystemSimulation(std::move(sys), x0, run.integration, static_cast<int>(spec.supports.size())) {
        if (run.keep_history)
            for (int node : spec.history_nodes)
                nodes_.emplace_back(system(), node, run.history_every, planned_steps(run.integration));
    }

    void add_outputs(ModelOutputs& out) const override {
        out.modes = system().mode_data();
        out.node_histories = nodes_;
    }

private:
    void view(const SampleT& sm, std::span<SupportState> out) override {
        for (NodeHistory& h : nodes_) h.record(sm.t, sm.x.head(system().modes()));
        for (std::size_t k = 0; k < out.size(); ++k) out[k] = {sm.ev.node_x[k], sm.ev.node_v[k], &sm.ev.support[k]};
    }
    std::vector<NodeHistory> nodes_;
};

}  // namespace

std::vector<SupportSite> FeTubeModel::supports(const RunSpec&) const {
    std::vector<SupportSite> out;
    for (const LooseSupport& s : spec.supports) out.push_back({s.node, s.params});
    return out;
}

std::unique_ptr<TubeSimulation> FeTubeModel::simulate(const RunSpec& run) const {
    const SchemeTraits& t = traits(run.integration.scheme);
    FeTube sys(spec, run.loads, t.inertia, run.skips, t.wall_rate, run.integration.duration_s);
    const FeTube::State x0 = sys.rest_state();  // runs start from rest (the paper's Case 3 does)
    return std::make_unique<FeTubeSimulation>(std::move(sys), x0, run, spec);
}

}  // namespace hxtube
