// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm campaign` and `pdm campaign merge` (docs/formats.md#flights-and-campaigns): many rehearsed missions over truth
// seeds, shardable across processes or machines, and the exact merge of the shards.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addCampaignCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
