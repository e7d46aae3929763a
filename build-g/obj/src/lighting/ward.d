build-g/obj/src/lighting/ward.o: src/lighting/ward.c src/lighting/model.h \
 src/internal.h include/softrast.h include/softrast/result.h \
 include/softrast/math.h include/softrast/context.h \
 include/softrast/result.h include/softrast/mesh.h \
 include/softrast/context.h include/softrast/math.h \
 include/softrast/scene.h include/softrast/lighting.h \
 include/softrast/scene.h include/softrast/render.h \
 include/softrast/mesh.h include/softrast/plan.h \
 include/softrast/render.h include/softrast/image.h \
 include/softrast/polygon.h include/softrast/artifacts.h \
 include/softrast/polygon.h include/softrast/accuracy.h \
 include/softrast/scene_file.h
src/lighting/model.h:
src/internal.h:
include/softrast.h:
include/softrast/result.h:
include/softrast/math.h:
include/softrast/context.h:
include/softrast/result.h:
include/softrast/mesh.h:
include/softrast/context.h:
include/softrast/math.h:
include/softrast/scene.h:
include/softrast/lighting.h:
include/softrast/scene.h:
include/softrast/render.h:
include/softrast/mesh.h:
include/softrast/plan.h:
include/softrast/render.h:
include/softrast/image.h:
include/softrast/polygon.h:
include/softrast/artifacts.h:
include/softrast/polygon.h:
include/softrast/accuracy.h:
include/softrast/scene_file.h:
