/* A minimal C host for valgrind (memcheck): loads an FMU's shared library and runs
 * instantiate / initialize / step / FMU state get-set-serialize-deserialize / reset / free
 * cycles, plus a double free of an instance and of a state, which the FMU must refuse
 * without touching freed memory.
 *
 * usage: host LIBRARY.so GUID CYCLES [VR=VALUE]   (a Real parameter set in initialization)
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef int fmi2Status;
typedef void (*Logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void *step_finished;
    void *env;
} Callbacks;

static void logger(void *env, const char *name, fmi2Status s, const char *cat, const char *msg, ...) {
    (void)env; (void)name; (void)s; (void)cat; (void)msg;
}

static void *need(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) { fprintf(stderr, "missing %s\n", name); exit(2); }
    return f;
}

int main(int argc, char **argv) {
    if (argc != 4 && argc != 5) { fprintf(stderr, "usage: host LIBRARY GUID CYCLES [VR=VALUE]\n"); return 2; }
    unsigned pvr = 0; double pvalue = 0.0;
    int has_parameter = argc == 5 && sscanf(argv[4], "%u=%lf", &pvr, &pvalue) == 2;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    fmi2Component (*instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int) = need(lib, "fmi2Instantiate");
    void (*free_instance)(fmi2Component) = need(lib, "fmi2FreeInstance");
    fmi2Status (*setup)(fmi2Component, int, double, double, int, double) = need(lib, "fmi2SetupExperiment");
    fmi2Status (*enter)(fmi2Component) = need(lib, "fmi2EnterInitializationMode");
    fmi2Status (*exit_init)(fmi2Component) = need(lib, "fmi2ExitInitializationMode");
    fmi2Status (*do_step)(fmi2Component, double, double, int) = need(lib, "fmi2DoStep");
    fmi2Status (*get_real)(fmi2Component, const unsigned *, size_t, double *) = need(lib, "fmi2GetReal");
    fmi2Status (*set_real)(fmi2Component, const unsigned *, size_t, const double *) = need(lib, "fmi2SetReal");
    fmi2Status (*get_state)(fmi2Component, fmi2FMUstate *) = need(lib, "fmi2GetFMUstate");
    fmi2Status (*set_state)(fmi2Component, fmi2FMUstate) = need(lib, "fmi2SetFMUstate");
    fmi2Status (*free_state)(fmi2Component, fmi2FMUstate *) = need(lib, "fmi2FreeFMUstate");
    fmi2Status (*state_size)(fmi2Component, fmi2FMUstate, size_t *) = need(lib, "fmi2SerializedFMUstateSize");
    fmi2Status (*serialize)(fmi2Component, fmi2FMUstate, char *, size_t) = need(lib, "fmi2SerializeFMUstate");
    fmi2Status (*deserialize)(fmi2Component, const char *, size_t, fmi2FMUstate *) = need(lib, "fmi2DeSerializeFMUstate");
    fmi2Status (*reset)(fmi2Component) = need(lib, "fmi2Reset");
    fmi2Status (*terminate)(fmi2Component) = need(lib, "fmi2Terminate");
    Callbacks cb = { logger, calloc, free, NULL, NULL };
    int cycles = atoi(argv[3]), failures = 0;
    for (int k = 0; k < cycles; k++) {
        fmi2Component c = instantiate("host", 1, argv[2], "", &cb, 0, k % 2);
        if (!c) { fprintf(stderr, "instantiate failed\n"); return 1; }
        failures += setup(c, 0, 0.0, 0.0, 0, 0.0) != 0;
        failures += enter(c) != 0;
        if (has_parameter) failures += set_real(c, &pvr, 1, &pvalue) != 0;
        failures += exit_init(c) != 0;
        double t = 0.0, y[2];
        unsigned vr[2] = { 0, 1 };
        for (int i = 0; i < 20; i++, t += 1e-3) failures += do_step(c, t, 1e-3, 1) != 0;
        get_real(c, vr, 2, y);
        fmi2FMUstate s = NULL, s2 = NULL;
        failures += get_state(c, &s) != 0;
        size_t n = 0;
        failures += state_size(c, s, &n) != 0;
        char *buf = malloc(n);
        failures += serialize(c, s, buf, n) != 0;
        failures += deserialize(c, buf, n, &s2) != 0;
        buf[n / 2] ^= 1; /* corrupted: must be refused (and latches the error state) */
        fmi2FMUstate s3 = NULL;
        failures += deserialize(c, buf, n, &s3) == 0;
        free(buf);
        failures += set_state(c, s2) != 0;
        fmi2FMUstate stale = s;
        failures += free_state(c, &s) != 0;
        failures += free_state(c, &stale) == 0; /* a stale state is refused */
        failures += free_state(c, &s2) != 0;
        failures += reset(c) != 0;
        failures += setup(c, 0, 0.0, 0.0, 0, 0.0) != 0;
        failures += enter(c) != 0;
        if (has_parameter) failures += set_real(c, &pvr, 1, &pvalue) != 0;
        failures += exit_init(c) != 0;
        failures += do_step(c, 0.0, 1e-3, 1) != 0;
        failures += terminate(c) != 0;
        free_instance(c);
        if (k % 3 == 0) free_instance(c); /* a double free: refused, nothing touched */
    }
    /* No dlclose: FMU objects kept out of address reuse stay reachable from the library. */
    printf("%d cycles, %d unexpected statuses\n", cycles, failures);
    return failures != 0;
}
