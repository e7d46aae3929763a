build-g/obj/src/result.o: src/result.c include/softrast/result.h
include/softrast/result.h:
