/* ui — a small C face on Dear ImGui (window mode only).
 *
 * The app draws the standard panel (views, parameters with their help as
 * tooltips, camera presets, timings, shader errors); labs may add lines of
 * their own with ui_text(). */
#ifndef SHADELAB_UI_H
#define SHADELAB_UI_H

#include <stdbool.h>

#include "shadelab/par.h"

#ifdef __cplusplus
extern "C" {
#endif

bool ui_init(void *glfw_window);
void ui_shutdown(void);
void ui_frame_begin(void);
void ui_frame_end(void); /* renders the draw lists into the bound framebuffer */

/* Starts/ends the side panel. */
void ui_panel_begin(const char *title);
void ui_panel_end(void);

/* A combo box over `names`; returns true when the choice changed. */
bool ui_choice(const char *label, const char *const *names, int count, int *current);
/* One widget per parameter; returns true when any value changed. */
bool ui_params(par_set_t *params);
void ui_text(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void ui_error_text(const char *text); /* red, wrapped */
void ui_separator(void);

/* True while ImGui wants the mouse / keyboard (the camera should not move). */
bool ui_wants_mouse(void);
bool ui_wants_keyboard(void);

#ifdef __cplusplus
}
#endif
#endif
