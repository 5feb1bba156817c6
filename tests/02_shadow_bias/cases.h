/* Lab 02 — records that the producer (produce.c) sends and the judges read. */
#ifndef LAB02_CASES_H
#define LAB02_CASES_H

#include <cglm/cglm.h>

/* What depth_pass_state() left in GL, one per call ("depth_state"). */
typedef struct depth_state_t {
    int offset_fill, cull; /* glIsEnabled(GL_POLYGON_OFFSET_FILL), glIsEnabled(GL_CULL_FACE) */
    float factor, units;   /* GL_POLYGON_OFFSET_FACTOR, GL_POLYGON_OFFSET_UNITS */
    int cull_mode;         /* GL_CULL_FACE_MODE */
    int front_face;        /* GL_FRONT_FACE: which winding GL_CULL_FACE_MODE's "front" means */
} depth_state_t;

/* One receiver plane for receiver_plane_bias() ("receiver_plane"): the probe
 * (shaders/probe_receiver.frag) draws RP_SIZE x RP_SIZE pixels of the plane
 * dot(plane.xyz, p) = plane.w as a camera sees it, projects each point with
 * a light's matrix into the shadow coordinate (s, t, d) and calls the
 * student's function there. Result per pixel: (s, t, d, bias). */
#define RP_SIZE 8
typedef struct rp_case_t {
    mat4 inv_view_proj;   /* the camera: NDC -> world */
    mat4 light_view_proj; /* world -> the light's clip space (orthographic or perspective) */
    vec4 plane;           /* xyz the normal, w the offset */
    float texel;          /* u_texel: 1 / resolution */
    int edge_on;          /* 1: every row shows the middle row, so the plane is seen as a line */
    float pad[2];
} rp_case_t;

#endif
