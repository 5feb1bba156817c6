/* volume — the parts of the shadow-volume types every lab links. */
#include "shadelab/volume.h"

#include <stdlib.h>
#include <string.h>

#include "shadelab/log.h"

bool vol_adjacency_alloc(vol_adjacency_t *adj, const mesh_cpu_t *mesh) {
    memset(adj, 0, sizeof *adj);
    if (mesh->index_count <= 0) return true;
    adj->edges = calloc((size_t)mesh->index_count, sizeof *adj->edges);
    if (!adj->edges) {
        log_error("out of memory for the edges of a %d-triangle mesh", mesh->index_count / 3);
        return false;
    }
    adj->capacity = mesh->index_count;
    return true;
}

void vol_adjacency_free(vol_adjacency_t *adj) {
    free(adj->edges);
    memset(adj, 0, sizeof *adj);
}
