/* Lab 02 — records that the producer (produce.c) sends and the judges read. */
#ifndef LAB02_CASES_H
#define LAB02_CASES_H

/* What depth_pass_state() left in GL, one per call ("depth_state"). */
typedef struct depth_state_t {
    int offset_fill, cull; /* glIsEnabled(GL_POLYGON_OFFSET_FILL), glIsEnabled(GL_CULL_FACE) */
    float factor, units;   /* GL_POLYGON_OFFSET_FACTOR, GL_POLYGON_OFFSET_UNITS */
    int cull_mode;         /* GL_CULL_FACE_MODE */
    int front_face;        /* GL_FRONT_FACE: which winding GL_CULL_FACE_MODE's "front" means */
} depth_state_t;

#endif
