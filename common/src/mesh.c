#include "shadelab/mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"

#define PI_F 3.14159265358979f

bool mesh_alloc(mesh_cpu_t *m, int vertex_count, int index_count) {
    memset(m, 0, sizeof *m);
    if (vertex_count <= 0 || index_count <= 0 || index_count % 3) {
        log_error("mesh_alloc: %d vertices / %d indices is not a triangle mesh", vertex_count, index_count);
        return false;
    }
    m->positions = calloc((size_t)vertex_count, sizeof(vec3));
    m->normals = calloc((size_t)vertex_count, sizeof(vec3));
    m->uvs = calloc((size_t)vertex_count, sizeof(vec2));
    m->indices = calloc((size_t)index_count, sizeof(uint32_t));
    if (!m->positions || !m->normals || !m->uvs || !m->indices) {
        mesh_free(m);
        log_error("mesh_alloc: out of memory for %d vertices", vertex_count);
        return false;
    }
    m->vertex_count = vertex_count;
    m->index_count = index_count;
    return true;
}

void mesh_free(mesh_cpu_t *m) {
    free(m->positions);
    free(m->normals);
    free(m->uvs);
    free(m->indices);
    memset(m, 0, sizeof *m);
}

static int or_default_i(int v, int d) { return v > 0 ? v : d; }
static float or_default_f(float v, float d) { return v > 0.0f ? v : d; }

/* A (cols+1) x (rows+1) vertex grid mapped through `fn`, two triangles per
 * cell wound counter-clockwise seen from the side `fn`'s normals point to. */
typedef void (*grid_fn)(const void *user, float u, float v, vec3 pos, vec3 nrm);

static bool make_grid(mesh_cpu_t *m, int cols, int rows, grid_fn fn, const void *user) {
    if (!mesh_alloc(m, (cols + 1) * (rows + 1), cols * rows * 6)) return false;
    for (int j = 0; j <= rows; j++)
        for (int i = 0; i <= cols; i++) {
            int k = j * (cols + 1) + i;
            float u = (float)i / (float)cols, v = (float)j / (float)rows;
            fn(user, u, v, m->positions[k], m->normals[k]);
            m->uvs[k][0] = u;
            m->uvs[k][1] = v;
        }
    uint32_t *idx = m->indices;
    for (int j = 0; j < rows; j++)
        for (int i = 0; i < cols; i++) {
            uint32_t a = (uint32_t)(j * (cols + 1) + i), b = a + 1;
            uint32_t c = a + (uint32_t)(cols + 1), d = c + 1;
            *idx++ = a;
            *idx++ = c;
            *idx++ = b;
            *idx++ = b;
            *idx++ = c;
            *idx++ = d;
        }
    return true;
}

static void plane_fn(const void *user, float u, float v, vec3 p, vec3 n) {
    const float *size = user;
    /* u runs along +x, v along +z: (a, c, b) = (0,0),(0,1),(1,0) is CCW from +y. */
    glm_vec3_copy((vec3){(u - 0.5f) * size[0], 0.0f, (v - 0.5f) * size[1]}, p);
    glm_vec3_copy((vec3){0.0f, 1.0f, 0.0f}, n);
}

bool mesh_plane(mesh_cpu_t *m, const mesh_plane_desc_t *d) {
    mesh_plane_desc_t z = {0};
    if (!d) d = &z;
    float size[2] = {or_default_f(d->size[0], 1.0f), or_default_f(d->size[1], 1.0f)};
    int seg = or_default_i(d->segments, 1);
    return make_grid(m, seg, seg, plane_fn, size);
}

typedef struct sphere_par_t {
    float r;
} sphere_par_t;
static void sphere_fn(const void *user, float u, float v, vec3 p, vec3 n) {
    const sphere_par_t *s = user;
    /* v = 0 at the south pole, rows go north; with phi growing with u the
     * grid's (a, c, b) triangles are counter-clockwise seen from outside. */
    float theta = v * PI_F, phi = u * 2.0f * PI_F;
    /* Exact poles: sinf(PI_F) is not 0, which would tilt the pole triangles. */
    float st = (v <= 0.0f || v >= 1.0f) ? 0.0f : sinf(theta), ct = v <= 0.0f ? 1.0f : v >= 1.0f ? -1.0f : cosf(theta);
    glm_vec3_copy((vec3){st * cosf(phi), -ct, st * sinf(phi)}, n);
    glm_vec3_scale(n, s->r, p);
}

bool mesh_sphere(mesh_cpu_t *m, const mesh_sphere_desc_t *d) {
    mesh_sphere_desc_t z = {0};
    if (!d) d = &z;
    sphere_par_t s = {or_default_f(d->radius, 0.5f)};
    return make_grid(m, or_default_i(d->slices, 32), or_default_i(d->stacks, 16), sphere_fn, &s);
}

typedef struct torus_par_t {
    float R, r;
} torus_par_t;
static void torus_fn(const void *user, float u, float v, vec3 p, vec3 n) {
    const torus_par_t *t = user;
    float a = u * 2.0f * PI_F, b = v * 2.0f * PI_F;
    vec3 dir = {cosf(a), 0.0f, sinf(a)};
    glm_vec3_copy((vec3){cosf(b) * dir[0], sinf(b), cosf(b) * dir[2]}, n);
    glm_vec3_copy((vec3){t->R * dir[0] + t->r * n[0], t->r * n[1], t->R * dir[2] + t->r * n[2]}, p);
}

bool mesh_torus(mesh_cpu_t *m, const mesh_torus_desc_t *d) {
    mesh_torus_desc_t z = {0};
    if (!d) d = &z;
    torus_par_t t = {or_default_f(d->ring_radius, 0.35f), or_default_f(d->tube_radius, 0.15f)};
    return make_grid(m, or_default_i(d->ring_segments, 48), or_default_i(d->tube_segments, 24), torus_fn, &t);
}

typedef struct knot_par_t {
    int p, q;
    float R, r;
} knot_par_t;
/* The (p, q) torus knot c(phi) = R/3 ((2 + cos q phi) cos p phi, -sin q phi,
 * (2 + cos q phi) sin p phi), with a tube of radius r around it. The frame
 * is built from the tangent and the y axis (never parallel: the horizontal
 * speed is at least p R / 3), so it is periodic and the seam closes. */
static void knot_point(const knot_par_t *k, float phi, vec3 c, vec3 dc) {
    float s = k->R / 3.0f, cq = cosf((float)k->q * phi), sq = sinf((float)k->q * phi);
    float cp = cosf((float)k->p * phi), sp = sinf((float)k->p * phi), rad = 2.0f + cq;
    glm_vec3_copy((vec3){s * rad * cp, -s * sq, s * rad * sp}, c);
    float drad = -(float)k->q * sq;
    glm_vec3_copy((vec3){s * (drad * cp - (float)k->p * rad * sp), -s * (float)k->q * cq,
                         s * (drad * sp + (float)k->p * rad * cp)},
                  dc);
}
static void knot_fn(const void *user, float u, float v, vec3 p, vec3 n) {
    const knot_par_t *k = user;
    vec3 c, t, side, up;
    knot_point(k, u * 2.0f * PI_F, c, t);
    glm_vec3_normalize(t);
    glm_vec3_cross(t, (vec3){0.0f, 1.0f, 0.0f}, side);
    glm_vec3_normalize(side);
    glm_vec3_cross(side, t, up);
    /* Angle decreasing with v: with u along the tangent this winds the
     * grid's triangles counter-clockwise seen from outside the tube. */
    float b = -v * 2.0f * PI_F;
    for (int i = 0; i < 3; i++) n[i] = cosf(b) * side[i] + sinf(b) * up[i];
    for (int i = 0; i < 3; i++) p[i] = c[i] + k->r * n[i];
}

bool mesh_torus_knot(mesh_cpu_t *m, const mesh_torus_knot_desc_t *d) {
    mesh_torus_knot_desc_t z = {0};
    if (!d) d = &z;
    knot_par_t k = {or_default_i(d->p, 2), or_default_i(d->q, 3), or_default_f(d->radius, 0.5f),
                    or_default_f(d->tube_radius, 0.08f)};
    return make_grid(m, or_default_i(d->segments, 256), or_default_i(d->tube_segments, 16), knot_fn, &k);
}

/* Box and cylinder are built from flat faces: quads given by a corner and
 * two edge vectors whose cross product points outward. */
static void add_quad(mesh_cpu_t *m, int *nv, int *ni, const vec3 o, const vec3 eu, const vec3 ev) {
    vec3 n;
    glm_vec3_cross((float *)eu, (float *)ev, n);
    glm_vec3_normalize(n);
    for (int k = 0; k < 4; k++) {
        float u = (float)(k & 1), v = (float)(k >> 1);
        for (int c = 0; c < 3; c++) m->positions[*nv + k][c] = o[c] + u * eu[c] + v * ev[c];
        glm_vec3_copy(n, m->normals[*nv + k]);
        m->uvs[*nv + k][0] = u;
        m->uvs[*nv + k][1] = v;
    }
    uint32_t b = (uint32_t)*nv;
    uint32_t q[6] = {b, b + 1, b + 3, b, b + 3, b + 2};
    memcpy(m->indices + *ni, q, sizeof q);
    *nv += 4;
    *ni += 6;
}

bool mesh_box(mesh_cpu_t *m, const mesh_box_desc_t *d) {
    mesh_box_desc_t z = {0};
    if (!d) d = &z;
    float sx = or_default_f(d->size[0], 1.0f) * 0.5f, sy = or_default_f(d->size[1], 1.0f) * 0.5f,
          sz = or_default_f(d->size[2], 1.0f) * 0.5f;
    if (!mesh_alloc(m, 24, 36)) return false;
    int nv = 0, ni = 0;
    add_quad(m, &nv, &ni, (vec3){sx, -sy, sz}, (vec3){0, 0, -2 * sz}, (vec3){0, 2 * sy, 0});  /* +x */
    add_quad(m, &nv, &ni, (vec3){-sx, -sy, -sz}, (vec3){0, 0, 2 * sz}, (vec3){0, 2 * sy, 0}); /* -x */
    add_quad(m, &nv, &ni, (vec3){-sx, sy, sz}, (vec3){2 * sx, 0, 0}, (vec3){0, 0, -2 * sz});  /* +y */
    add_quad(m, &nv, &ni, (vec3){-sx, -sy, -sz}, (vec3){2 * sx, 0, 0}, (vec3){0, 0, 2 * sz}); /* -y */
    add_quad(m, &nv, &ni, (vec3){-sx, -sy, sz}, (vec3){2 * sx, 0, 0}, (vec3){0, 2 * sy, 0});  /* +z */
    add_quad(m, &nv, &ni, (vec3){sx, -sy, -sz}, (vec3){-2 * sx, 0, 0}, (vec3){0, 2 * sy, 0}); /* -z */
    return !d->welded || mesh_weld(m, 1e-6f);
}

bool mesh_cylinder(mesh_cpu_t *m, const mesh_cylinder_desc_t *d) {
    mesh_cylinder_desc_t z = {0};
    if (!d) d = &z;
    float r = or_default_f(d->radius, 0.5f), h = or_default_f(d->height, 1.0f) * 0.5f;
    int n = or_default_i(d->slices, 32);
    /* side: n quads with smooth normals; caps: fans around a centre vertex. */
    if (!mesh_alloc(m, 2 * (n + 1) + 2 * (n + 2), 6 * n + 6 * n)) return false;
    int nv = 0, ni = 0;
    for (int i = 0; i <= n; i++) {
        float a = -2.0f * PI_F * (float)i / (float)n;
        vec3 dir = {cosf(a), 0.0f, sinf(a)};
        for (int k = 0; k < 2; k++) {
            glm_vec3_copy((vec3){r * dir[0], k ? h : -h, r * dir[2]}, m->positions[nv]);
            glm_vec3_copy(dir, m->normals[nv]);
            m->uvs[nv][0] = (float)i / (float)n;
            m->uvs[nv][1] = (float)k;
            nv++;
        }
    }
    for (int i = 0; i < n; i++) {
        uint32_t a = (uint32_t)(2 * i), b = a + 1, c = a + 2, e = a + 3;
        uint32_t q[6] = {a, c, b, c, e, b}; /* counter-clockwise seen from outside */
        memcpy(m->indices + ni, q, sizeof q);
        ni += 6;
    }
    for (int cap = 0; cap < 2; cap++) {
        float y = cap ? h : -h, ny = cap ? 1.0f : -1.0f;
        uint32_t centre = (uint32_t)nv;
        glm_vec3_copy((vec3){0, y, 0}, m->positions[nv]);
        glm_vec3_copy((vec3){0, ny, 0}, m->normals[nv]);
        m->uvs[nv][0] = m->uvs[nv][1] = 0.5f;
        nv++;
        for (int i = 0; i <= n; i++) {
            float a = -2.0f * PI_F * (float)i / (float)n;
            glm_vec3_copy((vec3){r * cosf(a), y, r * sinf(a)}, m->positions[nv]);
            glm_vec3_copy((vec3){0, ny, 0}, m->normals[nv]);
            m->uvs[nv][0] = 0.5f + 0.5f * cosf(a);
            m->uvs[nv][1] = 0.5f + 0.5f * sinf(a);
            nv++;
        }
        for (int i = 0; i < n; i++) {
            uint32_t a = centre + 1 + (uint32_t)i, b = a + 1;
            /* The rim angle decreases with i, which runs counter-clockwise
             * seen from +y: the top cap is (centre, a, b), the bottom reversed. */
            uint32_t t[3] = {centre, cap ? a : b, cap ? b : a};
            memcpy(m->indices + ni, t, sizeof t);
            ni += 3;
        }
    }
    return true;
}

void mesh_compute_normals(mesh_cpu_t *m) {
    memset(m->normals, 0, sizeof(vec3) * (size_t)m->vertex_count);
    for (int t = 0; t + 2 < m->index_count; t += 3) {
        uint32_t a = m->indices[t], b = m->indices[t + 1], c = m->indices[t + 2];
        vec3 e1, e2, n;
        glm_vec3_sub(m->positions[b], m->positions[a], e1);
        glm_vec3_sub(m->positions[c], m->positions[a], e2);
        glm_vec3_cross(e1, e2, n); /* length = twice the area: area weighting */
        glm_vec3_add(m->normals[a], n, m->normals[a]);
        glm_vec3_add(m->normals[b], n, m->normals[b]);
        glm_vec3_add(m->normals[c], n, m->normals[c]);
    }
    for (int i = 0; i < m->vertex_count; i++) glm_vec3_normalize(m->normals[i]);
}

void mesh_fit_centred(mesh_cpu_t *m, float size) {
    mesh_bounds_t b = mesh_bounds(m);
    vec3 extent, mid;
    glm_vec3_sub(b.max, b.min, extent);
    glm_vec3_center(b.min, b.max, mid);
    float largest = glm_vec3_max(extent), s = largest > 0.0f ? size / largest : 1.0f;
    mat4 t;
    glm_scale_make(t, (vec3){s, s, s});
    glm_translate(t, (vec3){-mid[0], -mid[1], -mid[2]});
    mesh_transform(m, t);
}

void mesh_transform(mesh_cpu_t *m, const mat4 model) {
    mat4 inv_t;
    mat3 nrm;
    glm_mat4_inv((vec4 *)model, inv_t);
    glm_mat4_transpose(inv_t);
    glm_mat4_pick3(inv_t, nrm);
    for (int i = 0; i < m->vertex_count; i++) {
        glm_mat4_mulv3((vec4 *)model, m->positions[i], 1.0f, m->positions[i]);
        glm_mat3_mulv(nrm, m->normals[i], m->normals[i]);
        glm_vec3_normalize(m->normals[i]);
    }
}

void mesh_flip(mesh_cpu_t *m) {
    for (int t = 0; t + 2 < m->index_count; t += 3) {
        uint32_t k = m->indices[t + 1];
        m->indices[t + 1] = m->indices[t + 2];
        m->indices[t + 2] = k;
    }
    for (int i = 0; i < m->vertex_count; i++) glm_vec3_negate(m->normals[i]);
}

bool mesh_append(mesh_cpu_t *dst, const mesh_cpu_t *src) {
    int nv = dst->vertex_count + src->vertex_count, ni = dst->index_count + src->index_count;
    vec3 *p = realloc(dst->positions, sizeof(vec3) * (size_t)nv);
    if (p) dst->positions = p;
    vec3 *n = realloc(dst->normals, sizeof(vec3) * (size_t)nv);
    if (n) dst->normals = n;
    vec2 *uv = realloc(dst->uvs, sizeof(vec2) * (size_t)nv);
    if (uv) dst->uvs = uv;
    uint32_t *idx = realloc(dst->indices, sizeof(uint32_t) * (size_t)ni);
    if (idx) dst->indices = idx;
    if (!p || !n || !uv || !idx) {
        log_error("mesh_append: out of memory");
        return false;
    }
    memcpy(dst->positions + dst->vertex_count, src->positions, sizeof(vec3) * (size_t)src->vertex_count);
    memcpy(dst->normals + dst->vertex_count, src->normals, sizeof(vec3) * (size_t)src->vertex_count);
    memcpy(dst->uvs + dst->vertex_count, src->uvs, sizeof(vec2) * (size_t)src->vertex_count);
    for (int i = 0; i < src->index_count; i++)
        dst->indices[dst->index_count + i] = src->indices[i] + (uint32_t)dst->vertex_count;
    dst->vertex_count = nv;
    dst->index_count = ni;
    return true;
}

/* Welding: vertices sorted by x, then each merged into the first earlier
 * vertex within `tolerance` (only neighbours in x need comparing), so a
 * 100k-vertex mesh welds in well under a second. */
typedef struct weld_key_t {
    float x;
    int index;
} weld_key_t;
static int by_x(const void *a, const void *b) {
    const weld_key_t *p = a, *q = b;
    return p->x < q->x ? -1 : p->x > q->x ? 1 : p->index - q->index;
}

bool mesh_weld(mesh_cpu_t *m, float tolerance) {
    int n = m->vertex_count;
    weld_key_t *keys = malloc(sizeof *keys * (size_t)n);
    int *remap = malloc(sizeof(int) * (size_t)n), *order = malloc(sizeof(int) * (size_t)n);
    if (!keys || !remap || !order) {
        free(keys), free(remap), free(order);
        log_error("mesh_weld: out of memory for %d vertices", n);
        return false;
    }
    for (int i = 0; i < n; i++) keys[i] = (weld_key_t){m->positions[i][0], i};
    qsort(keys, (size_t)n, sizeof *keys, by_x);
    for (int i = 0; i < n; i++) remap[i] = -1;
    /* A vertex not yet merged starts a cluster and takes in the unmerged
     * vertices within tolerance of it (ties in x sort by index, so the
     * result is deterministic). */
    for (int s = 0; s < n; s++) {
        int i = keys[s].index;
        if (remap[i] >= 0) continue;
        remap[i] = i;
        for (int t = s + 1; t < n && keys[t].x - keys[s].x <= tolerance; t++) {
            int j = keys[t].index;
            if (remap[j] < 0 && glm_vec3_distance(m->positions[i], m->positions[j]) <= tolerance) remap[j] = i;
        }
    }
    /* Compact: kept vertices keep their order. */
    int count = 0;
    for (int i = 0; i < n; i++)
        if (remap[i] == i) {
            order[i] = count;
            glm_vec3_copy(m->positions[i], m->positions[count]);
            glm_vec2_copy(m->uvs[i], m->uvs[count]);
            count++;
        }
    int kept = 0;
    for (int t = 0; t + 2 < m->index_count; t += 3) {
        uint32_t a = (uint32_t)order[remap[m->indices[t]]], b = (uint32_t)order[remap[m->indices[t + 1]]],
                 c = (uint32_t)order[remap[m->indices[t + 2]]];
        if (a == b || b == c || a == c) continue; /* collapsed (a sphere's pole) */
        m->indices[kept++] = a;
        m->indices[kept++] = b;
        m->indices[kept++] = c;
    }
    m->vertex_count = count;
    m->index_count = kept;
    free(keys), free(remap), free(order);
    mesh_compute_normals(m);
    return true;
}

mesh_bounds_t mesh_bounds(const mesh_cpu_t *m) {
    mesh_bounds_t b = {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    for (int i = 0; i < m->vertex_count; i++) {
        glm_vec3_minv(b.min, m->positions[i], b.min);
        glm_vec3_maxv(b.max, m->positions[i], b.max);
    }
    return b;
}

/* ---- GPU ---------------------------------------------------------------- */

bool mesh_upload(mesh_gpu_t *g, const mesh_cpu_t *m) {
    memset(g, 0, sizeof *g);
    size_t nv = (size_t)m->vertex_count;
    float *interleaved = malloc(nv * 8 * sizeof(float));
    if (!interleaved) return false;
    for (size_t i = 0; i < nv; i++) {
        memcpy(interleaved + i * 8, m->positions[i], 3 * sizeof(float));
        memcpy(interleaved + i * 8 + 3, m->normals[i], 3 * sizeof(float));
        memcpy(interleaved + i * 8 + 6, m->uvs[i], 2 * sizeof(float));
    }
    glGenVertexArrays(1, &g->vao);
    glBindVertexArray(g->vao);
    glGenBuffers(1, &g->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(nv * 8 * sizeof(float)), interleaved, GL_STATIC_DRAW);
    free(interleaved);
    glGenBuffers(1, &g->ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)((size_t)m->index_count * sizeof(uint32_t)), m->indices,
                 GL_STATIC_DRAW);
    const GLsizei stride = 8 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, (void *)(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, (void *)(6 * sizeof(float)));
    glBindVertexArray(0);
    g->index_count = m->index_count;
    return gl_check("uploading a mesh");
}

void mesh_draw(const mesh_gpu_t *g) {
    glBindVertexArray(g->vao);
    glDrawElements(GL_TRIANGLES, g->index_count, GL_UNSIGNED_INT, 0);
    glBindVertexArray(0);
}

void mesh_gpu_free(mesh_gpu_t *g) {
    if (g->vao) glDeleteVertexArrays(1, &g->vao);
    if (g->vbo) glDeleteBuffers(1, &g->vbo);
    if (g->ibo) glDeleteBuffers(1, &g->ibo);
    memset(g, 0, sizeof *g);
}

void mesh_draw_fullscreen(void) {
    /* Core profile needs a bound VAO even when no attribute is read. */
    static GLuint vao; /* per-context GL object name; contexts are sequential */
    if (!vao || !glIsVertexArray(vao)) glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}
