#pragma once
// Checks of scene files before a third-party reader sees them (scene_import.cpp). Open3D's PLY, OBJ
// and PCD readers and liboctomap's tree readers trust the counts and indices in a file: a face index
// past the vertices, a header count far beyond the file's size or a tree deeper than 16 levels made
// them read or write out of bounds, allocate terabytes or recurse without end (some found by the fuzz
// targets, some by reading the readers; docs/FUZZING.md). Each check walks the file as the reader
// will and throws one InputError naming the file and the problem; a file that passes is safe to hand
// over.
#include <string>

namespace explore {

/// PLY (ascii, binary_little_endian, binary_big_endian): header and every element of the body; face
/// lists (vertex_indices / vertex_index) must hold 3 to 1024 indices of existing vertices. Returns
/// whether the file has faces (a mesh) or not (a point cloud).
bool check_ply_file(const std::string& path);

/// Wavefront OBJ: every face, line and point index (v, vt, vn; 1-based or negative = relative) must
/// name an existing element, faces have at most 1024 vertices.
void check_obj_file(const std::string& path);

/// PCD: the header (FIELDS, SIZE, TYPE, COUNT consistent; WIDTH x HEIGHT = POINTS; DATA ascii, binary
/// or binary_compressed) and the data size it implies.
void check_pcd_file(const std::string& path);

/// STL, as Assimp tells the two forms apart: binary when the size is exactly 84 + 50 · (the triangle
/// count at byte 80); otherwise ASCII, which must follow the grammar strictly: one or more
/// "solid [name] (facet normal n n n outer loop vertex x y z (×3) endloop endfacet)* endsolid [name]"
/// with numbers that parse whole. (Assimp leaked its meshes on ASCII files it could not finish,
/// found by fuzz/fuzz_stl.cpp; a file that passes is one it reads to the end.)
void check_stl_file(const std::string& path);

/// OctoMap .bt (binary = true) or .ot: the header and the node stream (at most 16 levels; an .ot tree
/// of type OcTree, ColorOcTree or OcTreeStamped), which must fit in the file.
void check_octree_file(const std::string& path, bool binary);

}  // namespace explore
