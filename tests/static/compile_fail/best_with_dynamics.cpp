// Instantiates B-EST with a dynamics type. Built with AOBEST_BROKEN_DYNAMICS
// it uses a type without `propagate`, which must fail to compile with a
// diagnostic naming the DynamicsBackend concept; without it, the control
// case, it must compile.
#include "static/archetypes.hpp"

namespace at = aobest::archetype;

#ifdef AOBEST_BROKEN_DYNAMICS
using TestedDynamics = at::DynamicsWithoutPropagate;
#else
using TestedDynamics = at::Dynamics;
#endif

template class aobest::Best<TestedDynamics, at::Goal, at::Sampler, at::Cells>;

int main() { return 0; }
