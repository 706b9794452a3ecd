// smooth_normals.h — vertex normals for a mesh that has none, so that it is
// smooth-shaded: angle-weighted (Thürmer and Wüthrich 1998), with a crease
// angle beyond which neighbouring faces are not averaged and the vertex is
// split. The JSON format's "smooth_normals" (docs/scene-format.md) asks for it.
#pragma once

#include "scene/scene.h"

namespace vkray {

/// The crease angle of `"smooth_normals": true`: every face around a vertex is
/// averaged, whatever the angle between them.
constexpr float smooth_normals_no_crease = 180.0f;

/// Gives `mesh` per-vertex normals (replacing any it has), each the normalised
/// sum of the normals of the faces around the vertex, each weighted by the
/// face's angle at that corner (Thürmer and Wüthrich 1998, "Computing vertex
/// normals from polygonal facets"). At a corner of face f, only the faces whose
/// normals are within `crease_degrees` (0 to 180) of f's are summed, so a crease
/// sharper than that angle stays sharp: the corners of a vertex that get
/// different normals become different vertices (the first keeps the vertex's
/// index, the others are appended with its uv and colour). Faces meet at a
/// vertex where their corners have equal positions, so a seam of duplicated
/// vertices (at a uv seam) is smoothed across. Degenerate faces (no area) add
/// nothing; their corners take the sum of all the faces around, or +z when
/// there is none. Deterministic and idempotent: applied to its own result it
/// changes nothing.
void smooth_normals(Mesh& mesh, float crease_degrees);

} // namespace vkray
