// gltf.cpp — mesh_load_gltf (mesh.h) on top of tinygltf.
//
// The scene's node tree is flattened into one indexed triangle list in world
// space. Errors deep in the walk are thrown as std::runtime_error and turned
// into one logged message at the C boundary, so no exception reaches C.

#include "shadelab/log.h"
#include "shadelab/mesh.h"

#include <tiny_gltf.h> // implementation lives in -ltinygltf (Debian)

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace {

using Model = tinygltf::Model;
using Mat4 = std::array<double, 16>; // column-major, as glTF stores it

[[noreturn]] void fail(const std::string &msg) { throw std::runtime_error(msg); }

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 mul(const Mat4 &a, const Mat4 &b) {
    Mat4 r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
            for (int k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
    return r;
}

// A node's local matrix: either `matrix` or T * R * S (glTF 2.0, 5.25).
Mat4 local_matrix(const tinygltf::Node &n) {
    if (n.matrix.size() == 16) {
        Mat4 m;
        std::copy(n.matrix.begin(), n.matrix.end(), m.begin());
        return m;
    }
    Mat4 t = identity(), r = identity(), s = identity();
    if (n.translation.size() == 3)
        for (int i = 0; i < 3; ++i) t[12 + i] = n.translation[(size_t)i];
    if (n.rotation.size() == 4) {
        double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
        r = {1 - 2 * (y * y + z * z),
             2 * (x * y + z * w),
             2 * (x * z - y * w),
             0,
             2 * (x * y - z * w),
             1 - 2 * (x * x + z * z),
             2 * (y * z + x * w),
             0,
             2 * (x * z + y * w),
             2 * (y * z - x * w),
             1 - 2 * (x * x + y * y),
             0,
             0,
             0,
             0,
             1};
    }
    if (n.scale.size() == 3)
        for (int i = 0; i < 3; ++i) s[i * 5] = n.scale[(size_t)i];
    return mul(t, mul(r, s));
}

template <typename T> T load(const unsigned char *p) {
    T v;
    std::memcpy(&v, p, sizeof v); // buffers carry no alignment guarantee
    return v;
}

// Decodes one component; glTF data is little-endian, as is every host we
// target. Normalised integers map to [0,1] or [-1,1] (glTF 2.0, 3.11).
double component(const unsigned char *p, int type, bool normalized) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<uint32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return load<uint8_t>(p) / (normalized ? 255.0 : 1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<uint16_t>(p) / (normalized ? 65535.0 : 1.0);
    case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? std::max(load<int8_t>(p) / 127.0, -1.0) : load<int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return normalized ? std::max(load<int16_t>(p) / 32767.0, -1.0) : load<int16_t>(p);
    default: return 0.0; // other types are rejected by accessor_data
    }
}

// Validates an accessor against its buffer view and buffer and returns a
// pointer to its first element (nullptr: no bufferView, i.e. all zeros).
const unsigned char *accessor_data(const Model &m, int index, int want_components, const std::string &what,
                                   const tinygltf::Accessor **acc_out, size_t *stride_out) {
    const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
    if (index < 0 || (size_t)index >= m.accessors.size()) fail(name + " does not exist: accessor index out of range");
    const tinygltf::Accessor &a = m.accessors[(size_t)index];
    *acc_out = &a;
    if (a.sparse.isSparse) fail(name + " is sparse, which is not supported (re-export without sparse accessors)");
    const int csize = tinygltf::GetComponentSizeInBytes((uint32_t)a.componentType);
    const int ncomp = tinygltf::GetNumComponentsInType((uint32_t)a.type);
    if (ncomp != want_components || csize <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE ||
        a.componentType == TINYGLTF_COMPONENT_TYPE_INT)
        fail(name + " has an unexpected type or component type (" + std::to_string(ncomp) + " components of type " +
             std::to_string(a.componentType) + ")");
    if (a.count > (size_t)INT_MAX) fail(name + " has too many elements");
    const size_t elem = (size_t)csize * (size_t)ncomp;
    *stride_out = elem;
    if (a.bufferView < 0 || a.count == 0) return nullptr;
    if ((size_t)a.bufferView >= m.bufferViews.size())
        fail(name + " refers to bufferView " + std::to_string(a.bufferView) +
             ", which does not exist: accessor out of range");
    const tinygltf::BufferView &v = m.bufferViews[(size_t)a.bufferView];
    if (v.buffer < 0 || (size_t)v.buffer >= m.buffers.size())
        fail(name + " uses a bufferView whose buffer does not exist: accessor out of range");
    const std::vector<unsigned char> &buf = m.buffers[(size_t)v.buffer].data;
    const size_t stride = v.byteStride ? v.byteStride : elem;
    if (stride < elem) fail(name + " has a byteStride smaller than its element size");
    // 64-bit arithmetic: count <= INT_MAX and stride < 2^32 cannot overflow.
    const unsigned long long need =
        (unsigned long long)a.byteOffset + (unsigned long long)stride * (a.count - 1) + elem;
    if ((unsigned long long)v.byteOffset + v.byteLength > buf.size() || need > v.byteLength)
        fail(name + " reads past the end of its buffer: accessor out of range (the file is "
                    "inconsistent; re-export it)");
    *stride_out = stride;
    return buf.data() + v.byteOffset + a.byteOffset;
}

std::vector<float> read_floats(const Model &m, int index, int ncomp, const std::string &what) {
    const tinygltf::Accessor *a;
    size_t stride;
    const unsigned char *p = accessor_data(m, index, ncomp, what, &a, &stride);
    std::vector<float> out(a->count * (size_t)ncomp, 0.0f);
    const size_t csize = (size_t)tinygltf::GetComponentSizeInBytes((uint32_t)a->componentType);
    if (p)
        for (size_t i = 0; i < a->count; ++i)
            for (size_t k = 0; k < (size_t)ncomp; ++k)
                out[i * (size_t)ncomp + k] =
                    (float)component(p + i * stride + k * csize, a->componentType, a->normalized);
    // An infinite or NaN value makes the model invisible and, through the
    // scene's bounds, can take every shadow of the scene with it: refuse it.
    size_t bad = 0, first = 0;
    for (size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]) && bad++ == 0) first = i / (size_t)ncomp;
    if (bad)
        fail("accessor " + std::to_string(index) + " (" + what + ") holds " + std::to_string(bad) +
             (bad == 1 ? " value that is not a finite number" : " values that are not finite numbers") +
             " (infinity or NaN; the first in element " + std::to_string(first) +
             "): repair the model in a modelling tool or choose another");
    return out;
}

struct Flat {
    std::vector<float> pos, nrm, uv;
    std::vector<uint32_t> idx;
    int skipped = 0; // non-triangle primitives
};

// Area-weighted vertex normals: the unnormalised cross product of a triangle's
// edges has length 2 * area, so summing them weights by area for free.
void compute_normals(const std::vector<float> &pos, const std::vector<uint32_t> &idx, std::vector<float> &nrm) {
    nrm.assign(pos.size(), 0.0f);
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        const float *a = &pos[idx[t] * 3], *b = &pos[idx[t + 1] * 3], *c = &pos[idx[t + 2] * 3];
        const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const float n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                            e1[0] * e2[1] - e1[1] * e2[0]};
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) nrm[idx[t + (size_t)k] * 3 + (size_t)j] += n[j];
    }
}

// Normalises in place; a vertex touched only by degenerate triangles gets +y
// rather than a NaN that would poison shading.
void normalize_all(std::vector<float> &nrm) {
    for (size_t i = 0; i + 2 < nrm.size(); i += 3) {
        float *n = &nrm[i];
        const double len = std::sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
        if (len > 1e-20 && std::isfinite(len))
            for (int k = 0; k < 3; ++k) n[k] = (float)(n[k] / len);
        else
            n[0] = 0.0f, n[1] = 1.0f, n[2] = 0.0f;
    }
}

void add_primitive(const Model &m, const tinygltf::Primitive &prim, const std::string &where, const Mat4 &world,
                   Flat &out) {
    auto attr = [&](const char *name) {
        auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    if (attr("POSITION") < 0) fail(where + " has no POSITION attribute (required)");
    std::vector<float> pos = read_floats(m, attr("POSITION"), 3, where + " POSITION");
    const size_t n = pos.size() / 3;
    std::vector<float> nrm, uv;
    if (attr("NORMAL") >= 0) nrm = read_floats(m, attr("NORMAL"), 3, where + " NORMAL");
    if (attr("TEXCOORD_0") >= 0) uv = read_floats(m, attr("TEXCOORD_0"), 2, where + " TEXCOORD_0");
    if ((!nrm.empty() && nrm.size() != pos.size()) || (!uv.empty() && uv.size() != n * 2))
        fail(where + " has attributes with different vertex counts");
    if (uv.empty()) uv.assign(n * 2, 0.0f);

    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
        const tinygltf::Accessor *a;
        size_t stride;
        const unsigned char *p = accessor_data(m, prim.indices, 1, where + " indices", &a, &stride);
        if (a->componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a->componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
            a->componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
            fail(where + " indices must be unsigned byte, short or int");
        idx.resize(a->count, 0);
        for (size_t i = 0; p && i < a->count; ++i)
            idx[i] = (uint32_t)component(p + i * stride, a->componentType, false);
        for (uint32_t v : idx)
            if (v >= n)
                fail(where + " has index " + std::to_string(v) + " but only " + std::to_string(n) +
                     " vertices: index out of range");
    } else {
        idx.resize(n);
        for (size_t i = 0; i < n; ++i) idx[i] = (uint32_t)i;
    }
    if (idx.size() % 3 != 0) fail(where + " has " + std::to_string(idx.size()) + " indices, not a multiple of 3");

    // Positions by the world matrix; normals by its inverse transpose, which
    // is the cofactor matrix divided by the determinant (only its sign
    // matters since we renormalise, and cofactors survive a singular matrix).
    const Mat4 &w = world;
    for (size_t i = 0; i < n; ++i) {
        const double x = pos[i * 3], y = pos[i * 3 + 1], z = pos[i * 3 + 2];
        for (int r = 0; r < 3; ++r)
            pos[i * 3 + (size_t)r] = (float)(w[r] * x + w[4 + r] * y + w[8 + r] * z + w[12 + r]);
    }
    auto e = [&](int r, int c) { return w[c * 4 + r]; };
    double cof[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof[r][c] = e(r1, c1) * e(r2, c2) - e(r1, c2) * e(r2, c1);
        }
    const double det = e(0, 0) * cof[0][0] + e(0, 1) * cof[0][1] + e(0, 2) * cof[0][2];
    const double sign = det < 0 ? -1.0 : 1.0;
    for (size_t i = 0; i < nrm.size(); i += 3) {
        const double x = nrm[i], y = nrm[i + 1], z = nrm[i + 2];
        for (int r = 0; r < 3; ++r)
            nrm[i + (size_t)r] = (float)(sign * (cof[r][0] * x + cof[r][1] * y + cof[r][2] * z));
    }
    // A mirroring transform turns counter-clockwise faces clockwise (glTF 2.0,
    // 3.7.2.1); swapping two corners restores the CCW-outside convention.
    if (det < 0)
        for (size_t t = 0; t < idx.size(); t += 3) std::swap(idx[t + 1], idx[t + 2]);
    if (nrm.empty()) compute_normals(pos, idx, nrm);
    normalize_all(nrm);

    const size_t base = out.pos.size() / 3;
    if (base + n > (size_t)INT_MAX || out.idx.size() + idx.size() > (size_t)INT_MAX)
        fail(where + " makes the mesh too large (more than INT_MAX vertices or indices)");
    out.pos.insert(out.pos.end(), pos.begin(), pos.end());
    out.nrm.insert(out.nrm.end(), nrm.begin(), nrm.end());
    out.uv.insert(out.uv.end(), uv.begin(), uv.end());
    for (uint32_t v : idx) out.idx.push_back((uint32_t)(v + base));
}

void walk(const Model &m, int node, const Mat4 &parent, size_t depth, Flat &out) {
    if (node < 0 || (size_t)node >= m.nodes.size())
        fail("node " + std::to_string(node) + " does not exist (bad node index)");
    if (depth > m.nodes.size()) fail("the node hierarchy has a cycle through node " + std::to_string(node));
    const tinygltf::Node &n = m.nodes[(size_t)node];
    const Mat4 world = mul(parent, local_matrix(n));
    if (n.mesh >= 0) {
        if ((size_t)n.mesh >= m.meshes.size())
            fail("node " + std::to_string(node) + " refers to mesh " + std::to_string(n.mesh) +
                 ", which does not exist");
        const tinygltf::Mesh &mesh = m.meshes[(size_t)n.mesh];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string where =
                "mesh " + std::to_string(n.mesh) + " \"" + mesh.name + "\" primitive " + std::to_string(p);
            if (mesh.primitives[p].mode == TINYGLTF_MODE_TRIANGLES)
                add_primitive(m, mesh.primitives[p], where, world, out);
            else
                ++out.skipped;
        }
    }
    for (int child : n.children) walk(m, child, world, depth + 1, out);
}

// Roots to draw: the default scene, else scene 0, else every node that is
// nobody's child (files without scenes are legal glTF).
std::vector<int> root_nodes(const Model &m) {
    if (m.defaultScene >= 0 && (size_t)m.defaultScene < m.scenes.size()) return m.scenes[(size_t)m.defaultScene].nodes;
    if (!m.scenes.empty()) return m.scenes[0].nodes;
    std::vector<bool> child(m.nodes.size(), false);
    for (const auto &n : m.nodes)
        for (int c : n.children)
            if (c >= 0 && (size_t)c < child.size()) child[(size_t)c] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < m.nodes.size(); ++i)
        if (!child[i]) roots.push_back((int)i);
    return roots;
}

// Geometry only: textures are neither decoded nor required to exist.
bool skip_image(tinygltf::Image *, const int, std::string *, std::string *, int, int, const unsigned char *, int,
                void *) {
    return true;
}

template <typename T> T *copy_out(const std::vector<float> &v) {
    T *p = (T *)std::malloc(std::max<size_t>(v.size(), 1) * sizeof(float));
    if (!p) throw std::bad_alloc();
    std::memcpy(p, v.data(), v.size() * sizeof(float));
    return p;
}

} // namespace

extern "C" bool mesh_load_gltf(mesh_cpu_t *out, const char *path) {
    if (!out || !path) {
        log_error("mesh_load_gltf: out and path must not be NULL");
        return false;
    }
    std::memset(out, 0, sizeof *out);
    try {
        struct stat st;
        if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) {
            log_error("%s: cannot load glTF: no such file (check the path; it is relative to "
                      "the working directory)",
                      path);
            return false;
        }
        std::string ext = std::strrchr(path, '.') ? std::strrchr(path, '.') : "";
        for (char &c : ext) c = (char)std::tolower((unsigned char)c);
        if (ext != ".gltf" && ext != ".glb") {
            log_error("%s: cannot load glTF: unknown extension \"%s\" (expected .gltf or .glb)", path, ext.c_str());
            return false;
        }
        Model model;
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(skip_image, nullptr);
        std::string err, warn;
        const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                      : loader.LoadASCIIFromFile(&model, &err, &warn, path);
        if (!warn.empty()) log_warn("%s: glTF warning: %s", path, warn.c_str());
        if (!ok) {
            std::replace(err.begin(), err.end(), '\n', ' ');
            log_error("%s: cannot load glTF: parse error: %s (is it a valid glTF 2.0 %s file?)", path,
                      err.empty() ? "unknown error" : err.c_str(), ext.c_str());
            return false;
        }
        Flat flat;
        for (int root : root_nodes(model)) walk(model, root, identity(), 0, flat);
        if (flat.idx.empty())
            fail("no triangle primitives in the scene (" + std::to_string(flat.skipped) +
                 " non-triangle primitives skipped; export the model as triangles)");
        if (flat.skipped) log_warn("%s: skipped %d primitive(s) that are not triangle lists", path, flat.skipped);
        out->positions = copy_out<vec3>(flat.pos);
        out->normals = copy_out<vec3>(flat.nrm);
        out->uvs = copy_out<vec2>(flat.uv);
        out->indices = (uint32_t *)std::malloc(flat.idx.size() * sizeof(uint32_t));
        if (!out->indices) throw std::bad_alloc();
        std::memcpy(out->indices, flat.idx.data(), flat.idx.size() * sizeof(uint32_t));
        out->vertex_count = (int)(flat.pos.size() / 3);
        out->index_count = (int)flat.idx.size();
        return true;
    } catch (const std::bad_alloc &) {
        log_error("%s: cannot load glTF: out of memory", path);
    } catch (const std::exception &e) {
        log_error("%s: cannot load glTF: %s", path, e.what());
    } catch (...) {
        log_error("%s: cannot load glTF: unexpected exception", path);
    }
    std::free(out->positions);
    std::free(out->normals);
    std::free(out->uvs);
    std::free(out->indices);
    std::memset(out, 0, sizeof *out);
    return false;
}
