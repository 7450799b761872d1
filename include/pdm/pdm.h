// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The public API of the PDM Station core (docs/api.md): load a scenario, simulate a route, plan, predict
// under uncertainty, rehearse a flight, discharge a battery. Everything is in namespace pdm::api except the
// error types (pdm::Error and its kinds), which the whole core throws. Link the CMake target PdmCore::core.
#include "pdm/battery.h"
#include "pdm/error.h"
#include "pdm/fly.h"
#include "pdm/plan.h"
#include "pdm/planners.h"
#include "pdm/predict.h"
#include "pdm/scenario.h"
#include "pdm/simulate.h"
#include "pdm/values.h"
#include "pdm/version.h"
