#include "engine/effects/effect.hpp"

namespace swish {

LinearTerms linear_terms(const Model& m) {
  LinearTerms t;
  for (const auto& f : m.forces) f->add_linear_terms(m, t);
  return t;
}

}  // namespace swish
