// The wear-relevant metrics of one support (ImpactMetrics) as declared columns: the `run`
// summary, the transient analysis' /points columns and the /supports table all come from here.
#pragma once

#include <vector>

#include "column.hpp"
#include "hxtube/observers/impact_force_distribution.hpp"
#include "hxtube/observers/impact_metrics.hpp"
#include "hxtube/observers/response_spectrum.hpp"

namespace hxtube {

const std::vector<ColumnOf<ImpactMetrics>>& impact_metric_columns();

// Adds a metric column after the built-in ones (from a static initialiser, before any run):
// it then appears in the run summary, the transient analysis' /points columns and /supports.
bool register_impact_metric_column(ColumnOf<ImpactMetrics> column);

// One impact (a row of the /impacts tables), without its point or support.
const std::vector<ColumnOf<ImpactRecord>>& impact_record_columns();

// One bin of the impact peak forces' distribution (a random response's, a run file's).
const std::vector<ColumnOf<ImpactForceBin>>& impact_force_columns();

// One frequency of a support node's displacement PSD.
struct SpectrumRow {
    double f, y, z;
};
const std::vector<ColumnOf<SpectrumRow>>& spectrum_columns();
// A spectrum's rows.
std::vector<SpectrumRow> spectrum_rows(const ResponseSpectrum& s);

// The declaration of one metric by name (a std::logic_error if there is none: a programming
// error, not a user's).
const ColumnOf<ImpactMetrics>& impact_metric_column(const std::string& name);

}  // namespace hxtube
