// The ImGui adapter: the only C++ in the UI path, behind ui.h's C API.
#include "shadelab/ui.h"

#include <cstdarg>
#include <cstdio>

#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

static bool ui_ready;

bool ui_init(void *window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini files in the labs' folders
    ImGui::StyleColorsDark();
    if (!ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow *>(window), true)) return false;
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) return false;
    ui_ready = true;
    return true;
}

void ui_shutdown(void) {
    if (!ui_ready) return;
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    ui_ready = false;
}

void ui_frame_begin(void) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ui_frame_end(void) {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void ui_panel_begin(const char *title) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushItemWidth(230); // leaves room for the longest parameter names
}

void ui_panel_end(void) {
    ImGui::PopItemWidth();
    ImGui::End();
}

bool ui_choice(const char *label, const char *const *names, int count, int *current) {
    int before = *current;
    if (ImGui::BeginCombo(label, names[*current])) {
        for (int i = 0; i < count; i++)
            if (ImGui::Selectable(names[i], i == *current)) *current = i;
        ImGui::EndCombo();
    }
    return before != *current;
}

bool ui_params(par_set_t *set) {
    bool changed = false;
    for (int i = 0; i < set->count; i++) {
        const par_def_t *d = &set->defs[i];
        float v[3] = {set->values[i][0], set->values[i][1], set->values[i][2]};
        bool ranged = d->min != 0.0f || d->max != 0.0f;
        bool edited = false;
        switch (d->type) {
        case PAR_FLOAT:
            edited = ranged ? ImGui::SliderFloat(d->name, &v[0], d->min, d->max, "%.4g")
                            : ImGui::DragFloat(d->name, &v[0], 0.01f);
            break;
        case PAR_INT: {
            int iv = (int)v[0];
            edited = ranged ? ImGui::SliderInt(d->name, &iv, (int)d->min, (int)d->max) : ImGui::DragInt(d->name, &iv);
            v[0] = (float)iv;
            break;
        }
        case PAR_BOOL: {
            bool b = v[0] != 0.0f;
            edited = ImGui::Checkbox(d->name, &b);
            v[0] = b ? 1.0f : 0.0f;
            break;
        }
        case PAR_ENUM: {
            int n = 0;
            while (n < PAR_MAX_ITEMS && d->items[n]) n++;
            int cur = (int)v[0];
            edited = ui_choice(d->name, d->items, n, &cur);
            v[0] = (float)cur;
            break;
        }
        case PAR_VEC3:
            edited =
                ranged ? ImGui::SliderFloat3(d->name, v, d->min, d->max, "%.2f") : ImGui::DragFloat3(d->name, v, 0.01f);
            break;
        }
        if (d->help && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d->help);
        if (edited) {
            par_set_value(set, i, v);
            changed = true;
        }
    }
    return changed;
}

void ui_text(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    ImGui::TextV(fmt, ap);
    va_end(ap);
}

void ui_error_text(const char *text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

void ui_separator(void) { ImGui::Separator(); }
bool ui_wants_mouse(void) { return ui_ready && ImGui::GetIO().WantCaptureMouse; }
bool ui_wants_keyboard(void) { return ui_ready && ImGui::GetIO().WantCaptureKeyboard; }
