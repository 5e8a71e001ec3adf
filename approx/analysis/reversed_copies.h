#pragma once
// Whether every face of a soup has a reversed copy (the same corners, by position, the other way
// round): a double-sided export, whose faces cancel pairwise, so that it encloses no volume. The
// reader keeps one of each pair of copies; the exact operations ask this of the file's own faces.
#include "approx/mesh/polygon_soup.h"

namespace meshpro {

// False for a soup without faces of three distinct corners. A face written twice the same way is
// not cancelled by its copy: it needs as many reversed copies as copies.
bool every_face_has_reversed_copy(const PolygonSoup& soup);

}  // namespace meshpro
