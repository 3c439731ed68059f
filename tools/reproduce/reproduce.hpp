// `helmsman reproduce`: runs what the thesis's validation targets need and reports, for
// every id V01-V49 of configs/uhrin1976/validation-targets.csv, the thesis value beside
// the measured one. The measurement functions are also used by tests/validation.
//   targets.hpp   the rows and the measurements (targets_*.cpp, by thesis chapter)
//   runner.hpp    the run cache and ReproduceAll (independent targets in parallel)
//   writers.hpp   reproduction.csv/.md, the optimiser comparison, run directories
// The verb itself, with typed options and result, is tools/app/reproduce.hpp.
#pragma once
#include "runner.hpp"
#include "targets.hpp"
#include "writers.hpp"
