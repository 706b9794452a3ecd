// gltf_tinygltf.cpp — tinygltf's implementation, compiled once (see
// gltf_model.h for why it is not linked from libtinygltf.so). Its JSON parser
// is nlohmann-json, the project's.
#define TINYGLTF_IMPLEMENTATION
#include "io/gltf_model.h"
