/* host.c for FMI 3.0: loads an FMU's shared library and runs instantiate / initialize / step /
 * FMU state get-set-serialize-deserialize / corrupted state / reset / free cycles through the
 * FMI 3.0 functions, plus refused calls (event mode, Model Exchange, a wrong type, a step
 * before initialization), a double free of an instance and a stale state, which the FMU must
 * refuse without touching freed memory.
 *
 * usage: host3 LIBRARY.so TOKEN CYCLES [VR=VALUE]   (a Float64 parameter set in initialization)
 */
#include <dlfcn.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef int fmi3Status;
typedef void (*LogMessage)(void *, fmi3Status, const char *, const char *);

static int logged = 0;

static void log_message(void *env, fmi3Status s, const char *cat, const char *msg) {
    (void)env; (void)s; (void)cat; (void)msg;
    logged++;
}

static void *need(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) { fprintf(stderr, "missing %s\n", name); exit(2); }
    return f;
}

int main(int argc, char **argv) {
    if (argc != 4 && argc != 5) { fprintf(stderr, "usage: host3 LIBRARY TOKEN CYCLES [VR=VALUE]\n"); return 2; }
    unsigned pvr = 0; double pvalue = 0.0;
    int has_parameter = argc == 5 && sscanf(argv[4], "%u=%lf", &pvr, &pvalue) == 2;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    fmi3Instance (*instantiate)(const char *, const char *, const char *, bool, bool, bool, bool,
                                const unsigned *, size_t, void *, LogMessage, void *) =
        need(lib, "fmi3InstantiateCoSimulation");
    fmi3Instance (*instantiate_me)(const char *, const char *, const char *, bool, bool, void *, LogMessage) =
        need(lib, "fmi3InstantiateModelExchange");
    void (*free_instance)(fmi3Instance) = need(lib, "fmi3FreeInstance");
    fmi3Status (*enter)(fmi3Instance, bool, double, double, bool, double) = need(lib, "fmi3EnterInitializationMode");
    fmi3Status (*exit_init)(fmi3Instance) = need(lib, "fmi3ExitInitializationMode");
    fmi3Status (*enter_event)(fmi3Instance) = need(lib, "fmi3EnterEventMode");
    fmi3Status (*do_step)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *) = need(lib, "fmi3DoStep");
    fmi3Status (*get_float64)(fmi3Instance, const unsigned *, size_t, double *, size_t) = need(lib, "fmi3GetFloat64");
    fmi3Status (*set_float64)(fmi3Instance, const unsigned *, size_t, const double *, size_t) = need(lib, "fmi3SetFloat64");
    fmi3Status (*get_float32)(fmi3Instance, const unsigned *, size_t, float *, size_t) = need(lib, "fmi3GetFloat32");
    fmi3Status (*get_state)(fmi3Instance, fmi3FMUState *) = need(lib, "fmi3GetFMUState");
    fmi3Status (*set_state)(fmi3Instance, fmi3FMUState) = need(lib, "fmi3SetFMUState");
    fmi3Status (*free_state)(fmi3Instance, fmi3FMUState *) = need(lib, "fmi3FreeFMUState");
    fmi3Status (*state_size)(fmi3Instance, fmi3FMUState, size_t *) = need(lib, "fmi3SerializedFMUStateSize");
    fmi3Status (*serialize)(fmi3Instance, fmi3FMUState, unsigned char *, size_t) = need(lib, "fmi3SerializeFMUState");
    fmi3Status (*deserialize)(fmi3Instance, const unsigned char *, size_t, fmi3FMUState *) = need(lib, "fmi3DeserializeFMUState");
    fmi3Status (*reset)(fmi3Instance) = need(lib, "fmi3Reset");
    fmi3Status (*terminate)(fmi3Instance) = need(lib, "fmi3Terminate");
    int cycles = atoi(argv[3]), failures = 0;
    failures += instantiate_me("host", argv[2], "", false, false, NULL, log_message) != NULL;
    for (int k = 0; k < cycles; k++) {
        fmi3Instance c = instantiate("host", argv[2], "", false, k % 2, false, false, NULL, 0, NULL, log_message, NULL);
        if (!c) { fprintf(stderr, "instantiate failed\n"); return 1; }
        bool event, terminate_sim, early;
        double last;
        /* Refused: a step before initialization, nothing changes. */
        failures += do_step(c, 0.0, 1e-3, true, &event, &terminate_sim, &early, &last) == 0;
        failures += enter(c, false, 0.0, 0.0, false, 0.0) != 0;
        if (has_parameter) failures += set_float64(c, &pvr, 1, &pvalue, 1) != 0;
        failures += exit_init(c) != 0;
        failures += enter_event(c) == 0; /* no Event Mode: refused */
        double t = 0.0, y[2];
        unsigned vr[2] = { 0, 1 };
        for (int i = 0; i < 20; i++, t += 1e-3) {
            failures += do_step(c, t, 1e-3, true, &event, &terminate_sim, &early, &last) != 0;
            failures += event || terminate_sim || early;
        }
        get_float64(c, vr, 2, y, 2);
        fmi3FMUState s = NULL, s2 = NULL;
        failures += get_state(c, &s) != 0;
        size_t n = 0;
        failures += state_size(c, s, &n) != 0;
        unsigned char *buf = malloc(n);
        failures += serialize(c, s, buf, n) != 0;
        failures += deserialize(c, buf, n, &s2) != 0;
        buf[n / 2] ^= 1; /* corrupted: must be refused (and latches the error state) */
        fmi3FMUState s3 = NULL;
        failures += deserialize(c, buf, n, &s3) == 0;
        free(buf);
        failures += set_state(c, s2) != 0;
        fmi3FMUState stale = s;
        failures += free_state(c, &s) != 0;
        failures += free_state(c, &stale) == 0; /* a stale state is refused */
        failures += free_state(c, &s2) != 0;
        float f32;
        failures += get_float32(c, vr, 1, &f32, 1) == 0; /* no Float32 variable: fails */
        failures += reset(c) != 0;
        failures += enter(c, false, 0.0, 0.0, true, 1.0) != 0;
        if (has_parameter) failures += set_float64(c, &pvr, 1, &pvalue, 1) != 0;
        failures += exit_init(c) != 0;
        failures += do_step(c, 0.0, 1e-3, true, &event, &terminate_sim, &early, &last) != 0;
        failures += last != 1e-3;
        failures += terminate(c) != 0;
        free_instance(c);
        if (k % 3 == 0) free_instance(c); /* a double free: refused, nothing touched */
    }
    /* No dlclose: FMU objects kept out of address reuse stay reachable from the library. */
    printf("%d cycles, %d unexpected statuses, %d messages\n", cycles, failures, logged);
    return failures != 0 || logged == 0;
}
