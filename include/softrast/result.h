/* softrast/result.h: error codes shared by every module.
 *
 * Every fallible call returns an sr_result. SR_OK is 0; every other value
 * is an error. sr_result_str() gives a fixed one-line description, and
 * sr_context_errmsg() (context.h) the detail of the last error raised through
 * a context (file, line, which argument, ...).
 */
#ifndef SOFTRAST_RESULT_H
#define SOFTRAST_RESULT_H

#ifdef __cplusplus
extern "C" {
#endif

/* One list generates the enum and the strings, so they never drift apart. */
#define SR_RESULT_LIST(X)                                                      \
    X(SR_OK, "success")                                                        \
    X(SR_ERR_NULL, "a required pointer argument is NULL")                      \
    X(SR_ERR_INVALID, "invalid argument")                                      \
    X(SR_ERR_SIZE, "size is zero, negative or larger than supported")          \
    X(SR_ERR_OVERFLOW, "byte count overflows")                                 \
    X(SR_ERR_NOMEM, "out of memory")                                           \
    X(SR_ERR_NONFINITE, "a value is NaN or infinite")                          \
    X(SR_ERR_RANGE, "a value is out of its allowed range")                     \
    X(SR_ERR_IO, "input/output error")                                         \
    X(SR_ERR_PARSE, "malformed input")                                         \
    X(SR_ERR_UNSUPPORTED, "feature not supported by this build")

typedef enum sr_result {
#define SR__RESULT_ENUM(name, text) name,
    SR_RESULT_LIST(SR__RESULT_ENUM)
#undef SR__RESULT_ENUM
    SR_RESULT_COUNT
} sr_result;

/* A static, never-NULL description of r ("unknown error" for values outside
 * the list). */
const char *sr_result_str(sr_result r);

#ifdef __cplusplus
}
#endif
#endif
