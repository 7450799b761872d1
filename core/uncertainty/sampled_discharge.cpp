// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sampled_discharge.h"

#include "uncertainty/sample_streams.h"

namespace pdm {

SampledDischarge sampledDischarge(const BatteryParams& params, DischargeOptions options, double soc_sigma,
                                  int samples, std::uint64_t seed) {
  SampledDischarge out;
  const double mean = options.initial_soc;
  for (int i = 0; i < samples; ++i) {
    SeededRandom rng = sampleRandom(seed, SampleStream::Planning, static_cast<std::uint64_t>(i),
                                    static_cast<std::uint64_t>(SampleSource::Soc));
    double soc = mean + soc_sigma * rng.normal();
    for (int tries = 1; !(soc > 0.0 && soc <= 1.0) && tries < 1000; ++tries) soc = mean + soc_sigma * rng.normal();
    if (!(soc > 0.0 && soc <= 1.0)) soc = mean;
    options.initial_soc = soc;
    out.initial_soc.push_back(soc);
    const DischargeResult r = simulateConstantCurrentDischarge(params, options);
    if (r.reached_eod)
      out.eod_s.push_back(r.eod_time_s);
    else
      ++out.not_reached;
  }
  return out;
}

}  // namespace pdm
