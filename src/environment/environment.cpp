#include "ftsim/environment/environment.hpp"

namespace ftsim {

void UniformEnvironment::sample_into(double, const Vec6&, const Vec6&, const Particulars&,
                                     const SampleNeeds& needs, EnvironmentSample& s) const {
  s.reset();
  s.rho = rho;
  s.depth = s.depth_bow = s.depth_stern = depth;
  s.current = current;
  s.wind_speed = wind_speed;
  s.wind_from = wind_from;
  if (needs.held_banks && needs.held_banks != &s.bank) s.bank = *needs.held_banks;
}

}  // namespace ftsim
