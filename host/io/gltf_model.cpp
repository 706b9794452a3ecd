// gltf_model.cpp — see gltf_model.h.
#include "io/gltf_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>
#include <vector>

#include "core/error.h"
#include "core/file.h"
#include "io/gltf_json_types.h"
#include "io/json_reader.h"

namespace vkray::gltf {

namespace {

namespace fs = std::filesystem;

/// tinygltf's image callback: keeps an embedded image's encoded bytes for the
/// texture table (render/texture_table.h) to decode through OpenImageIO, and
/// nothing for an image with a URI, which is read from its file.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (!image->uri.empty() && image->uri.rfind("data:", 0) != 0) return true;
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

/// tinygltf's message, one line, without its trailing newline, cut to 300
/// characters (a bad data: URI is echoed whole, megabytes of it).
std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
    message.pop_back();
  if (message.size() > 300) message = message.substr(0, 300) + "...";
  return message;
}

// tinygltf's file access, replaced. Its own ExpandFilePath runs wordexp(3)
// on each URI without WRDE_NOCMD, so a buffer URI "$(cmd)" would run a
// command; and its ReadWholeFile opens anything, a FIFO included, and reads
// it whole. Here a URI is a path as it stands, and only regular files within
// the input size limit are read (core/file.h).
bool gltf_file_exists(const std::string& path, void*) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string gltf_expand_file_path(const std::string& path, void*) { return path; }

bool gltf_read_whole_file(std::vector<unsigned char>* out, std::string* err,
                          const std::string& path, void*) {
  try {
    const std::string bytes = read_input_file(path, path);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const InputError& e) {
    if (err != nullptr) *err += std::string(e.what()) + "\n";
    return false;
  }
}

bool gltf_write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                           void*) {
  if (err != nullptr) *err += "vkray writes no files while reading glTF\n";
  return false;
}

const char* type_name(int type) {
  switch (type) {
  case TINYGLTF_TYPE_SCALAR: return "SCALAR";
  case TINYGLTF_TYPE_VEC2: return "VEC2";
  case TINYGLTF_TYPE_VEC3: return "VEC3";
  case TINYGLTF_TYPE_VEC4: return "VEC4";
  case TINYGLTF_TYPE_MAT2: return "MAT2";
  case TINYGLTF_TYPE_MAT3: return "MAT3";
  case TINYGLTF_TYPE_MAT4: return "MAT4";
  default: return "an unknown type";
  }
}

/// The accessor, its bytes' start and stride, checked to lie in its buffer.
struct AccessorView {
  const tinygltf::Accessor* accessor = nullptr;
  const unsigned char* data = nullptr; ///< the first element
  size_t stride = 0;
  int component_size = 0;
};

AccessorView view_accessor(const GltfFile& file, int index, int components,
                           const std::string& path) {
  const tinygltf::Model& m = file.model;
  check_index(file, path, index, m.accessors.size(), "accessor");
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  const std::string where = path + " (accessor " + std::to_string(index) + ")";
  if (a.sparse.isSparse) file.fail(where, "sparse accessors are not supported");
  const int expected = components == 1 ? TINYGLTF_TYPE_SCALAR : components;
  if (a.type != expected)
    file.fail(where,
              std::string("expected type ") + type_name(expected) + ", got " + type_name(a.type));
  const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  if (size <= 0) file.fail(where, "unknown componentType " + std::to_string(a.componentType));
  AccessorView v{&a, nullptr, size_t(size) * size_t(components), size};
  if (a.count == 0) return v;
  if (a.bufferView < 0) file.fail(where, "an accessor without a bufferView is not supported");
  check_index(file, where + ".bufferView", a.bufferView, m.bufferViews.size(), "bufferView");
  const tinygltf::BufferView& bv = m.bufferViews[size_t(a.bufferView)];
  check_index(file, where + ".bufferView.buffer", bv.buffer, m.buffers.size(), "buffer");
  const tinygltf::Buffer& buffer = m.buffers[size_t(bv.buffer)];
  if (bv.byteStride != 0) v.stride = bv.byteStride;
  // each element takes a byte at least: a count of 2^62 must not wrap the sum below
  if (a.count > bv.byteLength || a.byteOffset > bv.byteLength)
    file.fail(where, "its " + std::to_string(a.count) + " elements reach past its bufferView (" +
                         std::to_string(bv.byteLength) + " bytes)");
  const size_t bytes = a.byteOffset + v.stride * (a.count - 1) + size_t(size) * size_t(components);
  if (a.byteOffset % size_t(size) != 0 || v.stride % size_t(size) != 0)
    file.fail(where, "its elements are not aligned to their component size");
  if (bytes > bv.byteLength)
    file.fail(where, "reaches past its bufferView (" + std::to_string(bytes) + " bytes of " +
                         std::to_string(bv.byteLength) + ")");
  if (bv.byteOffset + bv.byteLength > buffer.data.size())
    file.fail(where, "its bufferView reaches past buffer " + std::to_string(bv.buffer) + " (" +
                         std::to_string(bv.byteOffset + bv.byteLength) + " bytes of " +
                         std::to_string(buffer.data.size()) + ")");
  v.data = buffer.data.data() + bv.byteOffset + a.byteOffset;
  return v;
}

template <typename T> T load(const unsigned char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

} // namespace

void GltfFile::fail(const std::string& path, const std::string& problem) const {
  throw InputError(name + ": " + path + ": " + problem);
}

GltfFile read_gltf_file(const fs::path& path, const std::string& name) {
  check_input_file(path, name);
  {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    const std::string bytes = read_input_file(path, name);
    const std::string json = extension == ".glb" ? glb_json_chunk(bytes) : bytes;
    check_json_nesting(json, name); // tinygltf reads extras recursively
    check_json_types(json, name);
  }
  GltfFile file;
  file.name = name;
  file.base_dir = path.parent_path();
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&keep_image_bytes, nullptr);
  loader.SetFsCallbacks({&gltf_file_exists, &gltf_expand_file_path, &gltf_read_whole_file,
                         &gltf_write_whole_file, nullptr});
  std::string error, warning;
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  const bool ok = extension == ".glb"
                      ? loader.LoadBinaryFromFile(&file.model, &error, &warning, path.string())
                      : loader.LoadASCIIFromFile(&file.model, &error, &warning, path.string());
  if (!ok) {
    const std::string why = one_line(error.empty() ? warning : error);
    throw InputError(
        name + ": cannot read the glTF file: " + (why.empty() ? "tinygltf gave no reason" : why));
  }
  for (size_t i = 0; i < file.model.extensionsRequired.size(); ++i) {
    const std::string& ext = file.model.extensionsRequired[i];
    const bool known = std::any_of(std::begin(supported_extensions), std::end(supported_extensions),
                                   [&](const char* s) { return ext == s; });
    if (!known)
      file.fail("extensionsRequired[" + std::to_string(i) + "]",
                "unsupported extension '" + ext +
                    "' (vkray reads KHR_lights_punctual, KHR_materials_emissive_strength)");
  }
  return file;
}

void check_index(const GltfFile& file, const std::string& path, int index, size_t size,
                 const std::string& list) {
  if (index < 0 || size_t(index) >= size)
    file.fail(path, list + " " + std::to_string(index) + " is out of range (the file has " +
                        std::to_string(size) + ")");
}

std::vector<glm::vec4> read_floats(const GltfFile& file, int index, int components,
                                   const std::string& path) {
  const AccessorView v = view_accessor(file, index, components, path);
  const tinygltf::Accessor& a = *v.accessor;
  std::vector<glm::vec4> out(a.count, glm::vec4(0, 0, 0, 1));
  const int type = a.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
    file.fail(path + " (accessor " + std::to_string(index) + ")",
              "expected float or normalized integer components, got componentType " +
                  std::to_string(type));
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = v.data + i * v.stride;
    for (int c = 0; c < 4 && c < int(a.type == TINYGLTF_TYPE_SCALAR ? 1 : a.type); ++c) {
      const unsigned char* q = p + size_t(c) * size_t(v.component_size);
      float x = 0;
      switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: x = load<float>(q); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = float(load<uint8_t>(q)) / 255.0f; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: x = float(load<uint16_t>(q)) / 65535.0f; break;
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        x = std::max(float(load<int8_t>(q)) / 127.0f, -1.0f);
        break;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        x = std::max(float(load<int16_t>(q)) / 32767.0f, -1.0f);
        break;
      default:
        file.fail(path + " (accessor " + std::to_string(index) + ")",
                  "componentType " + std::to_string(type) + " cannot be normalized");
      }
      if (!std::isfinite(x))
        file.fail(path + " (accessor " + std::to_string(index) + ")",
                  "element " + std::to_string(i) + " is not finite");
      out[i][c] = x;
    }
  }
  return out;
}

std::vector<uint32_t> read_indices(const GltfFile& file, int index, const std::string& path) {
  const AccessorView v = view_accessor(file, index, 1, path);
  const tinygltf::Accessor& a = *v.accessor;
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = v.data + i * v.stride;
    switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = load<uint8_t>(p); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: out[i] = load<uint16_t>(p); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: out[i] = load<uint32_t>(p); break;
    default:
      file.fail(path + " (accessor " + std::to_string(index) + ")",
                "expected unsigned byte, short or int indices, got componentType " +
                    std::to_string(a.componentType));
    }
  }
  return out;
}

} // namespace vkray::gltf
