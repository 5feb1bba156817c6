#include "shadelab/rt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <embree3/rtcore.h>

#include "shadelab/log.h"

struct rt_scene_t {
    RTCDevice device;
    RTCScene scene;
    float diagonal;  /* of the bounds: sets the shadow rays' start offset */
    mesh_cpu_t mesh; /* the world mesh, for rt_trace's interpolation */
    int *object_of;  /* per triangle (rt_create_scene), else NULL */
    vec3 *albedo;    /* per scene object */
};

static void on_error(void *user, enum RTCError code, const char *str) {
    (void)user;
    log_error("Embree error %d: %s", (int)code, str ? str : "");
}

rt_scene_t *rt_create(const mesh_cpu_t *m) {
    if (!m || m->index_count < 3) {
        log_error("rt_create: the scene has no triangles");
        return NULL;
    }
    rt_scene_t *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    s->device = rtcNewDevice(NULL);
    if (!s->device) {
        log_error("Embree could not create a device (CPU without SSE2?)");
        free(s);
        return NULL;
    }
    rtcSetDeviceErrorFunction(s->device, on_error, NULL);
    s->scene = rtcNewScene(s->device);
    RTCGeometry g = rtcNewGeometry(s->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    float *v = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                       (size_t)m->vertex_count);
    unsigned *idx = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                            (size_t)m->index_count / 3);
    if (!v || !idx) {
        rtcReleaseGeometry(g);
        rt_destroy(s);
        return NULL;
    }
    memcpy(v, m->positions, sizeof(float) * 3 * (size_t)m->vertex_count);
    memcpy(idx, m->indices, sizeof(unsigned) * (size_t)m->index_count);
    rtcCommitGeometry(g);
    rtcAttachGeometry(s->scene, g);
    rtcReleaseGeometry(g);
    mesh_bounds_t b = mesh_bounds(m);
    s->diagonal = glm_vec3_distance(b.min, b.max);
    rtcSetSceneBuildQuality(s->scene, RTC_BUILD_QUALITY_HIGH);
    rtcCommitScene(s->scene);
    if (!mesh_alloc(&s->mesh, m->vertex_count, m->index_count)) {
        rt_destroy(s);
        return NULL;
    }
    memcpy(s->mesh.positions, m->positions, sizeof(vec3) * (size_t)m->vertex_count);
    memcpy(s->mesh.normals, m->normals, sizeof(vec3) * (size_t)m->vertex_count);
    memcpy(s->mesh.indices, m->indices, sizeof(uint32_t) * (size_t)m->index_count);
    return s;
}

rt_scene_t *rt_create_scene(const scene_t *scene, bool casters_only) {
    mesh_cpu_t world = {0};
    if (!scene_world_mesh(scene, casters_only, &world)) {
        mesh_free(&world);
        return NULL;
    }
    rt_scene_t *s = rt_create(&world);
    mesh_free(&world);
    if (!s) return NULL;
    s->object_of = malloc(sizeof(int) * (size_t)(s->mesh.index_count / 3));
    s->albedo = calloc(SCENE_MAX_OBJECTS, sizeof(vec3));
    if (!s->object_of || !s->albedo) {
        rt_destroy(s);
        return NULL;
    }
    /* scene_world_mesh appends the objects in order: their triangles follow
     * one another, each object's index_count / 3 of them. */
    int tri = 0;
    for (int i = 0; i < scene->count; i++) {
        const scene_object_t *o = &scene->objects[i];
        if (o->hidden || (casters_only && !o->caster)) continue;
        glm_vec3_copy((float *)o->color, s->albedo[i]);
        for (int k = 0; k < o->mesh.index_count / 3; k++) s->object_of[tri++] = i;
    }
    return s;
}

void rt_destroy(rt_scene_t *s) {
    if (!s) return;
    if (s->scene) rtcReleaseScene(s->scene);
    if (s->device) rtcReleaseDevice(s->device);
    mesh_free(&s->mesh);
    free(s->object_of);
    free(s->albedo);
    free(s);
}

static void make_ray(struct RTCRay *r, const vec3 o, const vec3 d, float tnear, float tfar) {
    r->org_x = o[0];
    r->org_y = o[1];
    r->org_z = o[2];
    r->dir_x = d[0];
    r->dir_y = d[1];
    r->dir_z = d[2];
    r->tnear = tnear;
    r->tfar = tfar;
    r->mask = 0xFFFFFFFFu;
    r->flags = 0;
    r->time = 0.0f;
}

bool rt_occluded(rt_scene_t *s, const vec3 o, const vec3 d, float tnear, float tfar) {
    struct RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    struct RTCRay r;
    make_ray(&r, o, d, tnear, tfar);
    rtcOccluded1(s->scene, &ctx, &r);
    return r.tfar == -INFINITY; /* Embree marks a hit this way */
}

/* The first hit of the ray, as Embree reports it; false when none. */
static bool first_hit(rt_scene_t *s, const vec3 o, const vec3 d, float tnear, float tfar, struct RTCRayHit *rh) {
    struct RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    make_ray(&rh->ray, o, d, tnear, tfar);
    rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(s->scene, &ctx, rh);
    return rh->hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

float rt_intersect(rt_scene_t *s, const vec3 o, const vec3 d, float tnear, float tfar, int *tri) {
    struct RTCRayHit rh;
    if (!first_hit(s, o, d, tnear, tfar, &rh)) return INFINITY;
    if (tri) *tri = (int)rh.hit.primID;
    return rh.ray.tfar;
}

bool rt_trace(rt_scene_t *s, const vec3 o, const vec3 d, float tnear, float tfar, rt_hit_t *hit) {
    memset(hit, 0, sizeof *hit);
    hit->t = INFINITY;
    hit->triangle = hit->object = -1;
    struct RTCRayHit rh;
    if (!first_hit(s, o, d, tnear, tfar, &rh)) return false;
    int tri = (int)rh.hit.primID;
    hit->t = rh.ray.tfar;
    hit->triangle = tri;
    hit->object = s->object_of ? s->object_of[tri] : -1;
    hit->barycentric[0] = rh.hit.u;
    hit->barycentric[1] = rh.hit.v;
    const uint32_t *idx = s->mesh.indices + 3 * tri;
    float w[3] = {1.0f - rh.hit.u - rh.hit.v, rh.hit.u, rh.hit.v};
    for (int k = 0; k < 3; k++) {
        glm_vec3_muladds(s->mesh.positions[idx[k]], w[k], hit->position);
        glm_vec3_muladds(s->mesh.normals[idx[k]], w[k], hit->normal);
    }
    glm_vec3_normalize(hit->normal);
    vec3 e1, e2;
    glm_vec3_sub(s->mesh.positions[idx[1]], s->mesh.positions[idx[0]], e1);
    glm_vec3_sub(s->mesh.positions[idx[2]], s->mesh.positions[idx[0]], e2);
    glm_vec3_cross(e1, e2, hit->face_normal);
    glm_vec3_normalize(hit->face_normal);
    if (hit->object >= 0) glm_vec3_copy(s->albedo[hit->object], hit->albedo);
    return true;
}

void rt_unproject(const mat4 inv_vp, int x, int y, float depth, int w, int h, vec3 out) {
    vec4 ndc = {2.0f * ((float)x + 0.5f) / (float)w - 1.0f, 1.0f - 2.0f * ((float)y + 0.5f) / (float)h,
                2.0f * depth - 1.0f, 1.0f};
    vec4 p;
    glm_mat4_mulv((vec4 *)inv_vp, ndc, p);
    glm_vec3_scale(p, 1.0f / p[3], out);
}

bool rt_shadow_mask(rt_scene_t *rt, const img_t *depth, const mat4 inv_vp, bool directional, const vec3 dir_or_pos,
                    img_t *out) {
    if (!img_alloc(out, depth->width, depth->height, 1)) return false;
    /* Start the shadow ray a little off the surface: the reconstructed point
     * carries depth-buffer quantisation, and the ray must not hit the very
     * triangle it starts on. */
    float t_min = 2e-3f * rt->diagonal;
    for (int y = 0; y < depth->height; y++)
        for (int x = 0; x < depth->width; x++) {
            float d = *img_px(depth, x, y);
            float *o = img_px(out, x, y);
            if (d >= 1.0f) {
                *o = -1.0f;
                continue;
            }
            vec3 p, dir;
            rt_unproject(inv_vp, x, y, d, depth->width, depth->height, p);
            float t_max = INFINITY;
            if (directional) {
                glm_vec3_normalize_to((float *)dir_or_pos, dir);
            } else {
                glm_vec3_sub((float *)dir_or_pos, p, dir);
                t_max = glm_vec3_norm(dir) - t_min;
                glm_vec3_normalize(dir);
            }
            *o = rt_occluded(rt, p, dir, t_min, t_max) ? 0.0f : 1.0f;
        }
    return true;
}
