#pragma once
// A family of generated decks for the eigensolver's robustness tests and benchmarks
// (docs/eigensolver.md, "Test family"): multi-span viaducts of simply supported girders tied
// to their piers by *EQUATION bearings, as long sea-crossing viaducts are built. Identical
// spans give eigenvalue clusters as wide as the number of spans (the girders couple only
// through the pier tops); the other knobs give the remaining members of the family.

#include <cstdint>
#include <string>

namespace wvbi::bench {

struct ViaductSpec {
  int spans = 180;                 // girders, each its own simply supported beam
  double span_m = 72.0;            // girder length (identical spans)
  double element_length_m = 0.5;   // target element length of the girders
  int pier_elements = 10;          // B31 elements per pier
  double pier_height_m = 30.0;
  // Span lengths drawn uniformly from [0.6, 1.4] × span_m with this seed (0: all identical).
  std::uint64_t random_seed = 0;
  // Parallel copies of the whole viaduct, not connected to each other (twin bridges): every
  // eigenvalue becomes exactly `copies`-fold.
  int copies = 1;
  // No *BOUNDARY at all: the pier bases are free too, and the bearings tie all six DOFs so that
  // each copy is one free body (six rigid-body modes per copy, no mechanism).
  bool free_free = false;
  // Girders with DENSITY=0.0 and their mass lumped as translational MASS elements only: the
  // girders' rotations carry no mass (M singular).
  bool massless_rotations = false;
  // Leave the torsion about the girder axis untied at the bearings: every span then has a
  // torsion mechanism (stiffness-free rotation about its axis, mass from the polar inertia).
  bool torsion_mechanism = false;
  int modes = 100;                 // the *FREQUENCY request written into the deck
};

// The deck as Abaqus/CalculiX .inp text.
std::string viaduct_inp(const ViaductSpec& spec);

}  // namespace wvbi::bench
