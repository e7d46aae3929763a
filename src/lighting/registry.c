/* lighting/registry.c: the library's lighting models by name, and setting
 * a model's parameters by name (for scene files and the command-line tool).
 *
 * In: a name (and values). Out: the const model table, or a parameter
 * descriptor, or a params struct with one field set after range checks.
 */
#include <string.h>
#include "model.h"

static const sr_lighting_model *const model_list[] = {
    &sr_lighting_lambert,  &sr_lighting_phong,         &sr_lighting_blinn_phong, &sr_lighting_toon,
    &sr_lighting_oren_nayar, &sr_lighting_minnaert, &sr_lighting_cook_torrance, &sr_lighting_ward,
};

#define MODEL_COUNT ((int)(sizeof model_list / sizeof model_list[0]))

const sr_lighting_model *const *sr_lighting_models(int *count)
{
    if (count) *count = MODEL_COUNT;
    return model_list;
}

const sr_lighting_model *sr_lighting_find(const char *name)
{
    if (!name) return NULL;
    for (int i = 0; i < MODEL_COUNT; i++)
        if (strcmp(model_list[i]->name, name) == 0) return model_list[i];
    return NULL;
}

const sr_lighting_param *sr_lighting_param_find(const sr_lighting_model *model, const char *name)
{
    if (!model || !name || !model->params) return NULL;
    for (int i = 0; i < model->param_count; i++)
        if (strcmp(model->params[i].name, name) == 0) return &model->params[i];
    return NULL;
}

sr_result sr_lighting_param_set(const sr_lighting_model *model, void *params, const char *name,
                                const float *values, int count)
{
    if (!model || !params || !name || !values) return SR_ERR_NULL;
    const sr_lighting_param *param = sr_lighting_param_find(model, name);
    if (!param || count != param->components) return SR_ERR_INVALID;
    if (param->offset + (size_t)count * sizeof(float) > model->params_size) return SR_ERR_INVALID;
    for (int i = 0; i < count; i++) {
        if (!isfinite(values[i])) return SR_ERR_NONFINITE;
        if (values[i] < param->min || values[i] > param->max) return SR_ERR_RANGE;
    }
    memcpy((unsigned char *)params + param->offset, values, (size_t)count * sizeof(float));
    return SR_OK;
}
