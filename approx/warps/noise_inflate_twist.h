#pragma once
// Warps: vertices move, connectivity stays. -noise, -inflate, -fun.
#include <random>

#include "approx/mesh/mesh.h"

namespace meshpro {

// Moves each vertex by a random vector: length uniform in [0, factor x its average edge length],
// direction uniform on the sphere. Repeatable for a given generator state.
// Throws std::invalid_argument for a negative or non-finite factor.
void add_noise(Mesh& mesh, double factor, std::mt19937_64& rng);

// Moves each vertex along its (area-weighted) normal by factor x its average edge length;
// a negative factor deflates.
void inflate(Mesh& mesh, double factor);

// -fun: a twist. Each vertex turns about the vertical (y) axis through the bounding-box centre by
// an angle growing linearly with its height, from 0 at the bottom to a quarter turn at the top.
void twist(Mesh& mesh);

}  // namespace meshpro
