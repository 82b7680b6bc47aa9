/* printf-formats an FMU's log message and passes the text to the Rust master. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void fmi_master_log(void *env, const char *instance, int status, const char *category,
                    const char *message);

void fmi_master_logger(void *env, const char *instance, int status, const char *category,
                       const char *message, ...) {
    char small[1024];
    va_list ap;
    if (message == NULL) {
        fmi_master_log(env, instance, status, category, "");
        return;
    }
    va_start(ap, message);
    int n = vsnprintf(small, sizeof small, message, ap);
    va_end(ap);
    if (n < 0) {
        fmi_master_log(env, instance, status, category, message);
        return;
    }
    if ((size_t)n < sizeof small) {
        fmi_master_log(env, instance, status, category, small);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (big == NULL) {
        fmi_master_log(env, instance, status, category, small);
        return;
    }
    va_start(ap, message);
    vsnprintf(big, (size_t)n + 1, message, ap);
    va_end(ap);
    fmi_master_log(env, instance, status, category, big);
    free(big);
}
