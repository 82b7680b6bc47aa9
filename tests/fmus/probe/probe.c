/* HarnessProbe: a small FMI 2.0 co-simulation FMU, not built with this project's layer, for
 * the general-harness tests (issue 14). Every variable type as input and output (Real,
 * Integer, an Enumeration, Boolean, String), a resource file read at instantiation (the
 * resource URI percent-decoded as RFC 3986 asks), termination (stopAfter steps) and discard
 * (a step past discardAt), canInterpolateInputs = false, and a stop time it enforces.
 * All 34 FMI 2.0 common and co-simulation functions are exported; those it does not support
 * log and return fmi2Error. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define EXPORT __attribute__((visibility("default")))
#define GUID "{7c1f6a2e-harness-probe-1}"
#define NR 5
#define NI 6
#define NB 2
#define NS 3

typedef struct {
    fmi2CallbackFunctions cb;
    char name[128];
    double r[NR];
    int i[NI];
    int b[NB];
    char s[NS][512];
    double time, start, stop, last_successful;
    int stop_defined, terminated, initialized;
} Probe;

static void logf_(Probe *p, fmi2Status st, const char *fmt, ...) {
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (p && p->cb.logger) p->cb.logger(p->cb.componentEnvironment, p->name, st, "logAll", "%s", msg);
}

/* Feedthrough outputs from the inputs. */
static void calculate(Probe *p) {
    p->r[0] = p->time;
    p->i[2] = 2 * p->i[1];
    p->i[5] = p->i[4];
    p->b[1] = !p->b[0];
    snprintf(p->s[1], sizeof p->s[1], "got %.500s", p->s[0]);
}

static int hex(int c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* file:///a/b%41 -> /a/bA; NULL if not a file URI or badly encoded. */
static int uri_to_path(const char *uri, char *out, size_t n) {
    const char *p;
    size_t k = 0;
    if (strncmp(uri, "file://", 7) != 0) return 0;
    p = uri + 7;
    if (strncmp(p, "localhost/", 10) == 0) p += 9;
    if (*p != '/') return 0;
    for (; *p && k + 1 < n; p++) {
        if (*p == '%') {
            int h = hex(p[1]), l = h < 0 ? -1 : hex(p[2]);
            if (h < 0 || l < 0) return 0;
            out[k++] = (char)(16 * h + l);
            p += 2;
        } else {
            out[k++] = *p;
        }
    }
    out[k] = 0;
    return 1;
}

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
    (void)on; (void)n; (void)cats;
    return c ? fmi2OK : fmi2Error;
}

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                                     const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    Probe *p;
    char dir[4096], file[4200], line[512];
    FILE *f;
    (void)visible; (void)logging;
    if (!cb || !name) return NULL;
    p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->cb = *cb;
    snprintf(p->name, sizeof p->name, "%s", name);
    if (type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) {
        logf_(p, fmi2Error, "wrong fmuType or GUID");
        free(p);
        return NULL;
    }
    if (!resources || !uri_to_path(resources, dir, sizeof dir)) {
        logf_(p, fmi2Error, "fmuResourceLocation %s is not a file URI", resources ? resources : "(null)");
        free(p);
        return NULL;
    }
    snprintf(file, sizeof file, "%s/probe.txt", dir);
    f = fopen(file, "r");
    if (!f) {
        logf_(p, fmi2Error, "Failed to open resource file %s", file);
        free(p);
        return NULL;
    }
    if (!fgets(line, sizeof line, f)) line[0] = 0;
    fclose(f);
    line[strcspn(line, "\r\n")] = 0;
    snprintf(p->s[2], sizeof p->s[2], "%s", line);
    p->r[3] = 1.0;  /* gain */
    p->r[4] = -1.0; /* discardAt */
    p->i[4] = 1;    /* mode_in */
    calculate(p);
    return p;
}

EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol, fmi2Real start,
                                      fmi2Boolean stop_defined, fmi2Real stop) {
    Probe *p = c;
    (void)tol_defined; (void)tol;
    if (!p) return fmi2Error;
    p->start = p->time = p->last_successful = start;
    p->stop_defined = stop_defined;
    p->stop = stop;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Probe *p = c;
    if (!p) return fmi2Error;
    p->initialized = 1;
    calculate(p);
    return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    Probe *p = c;
    if (!p) return fmi2Error;
    logf_(p, fmi2OK, "fmi2Terminate at t = %g after %d steps", p->time, p->i[0]);
    return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Probe *p = c;
    char keep[512];
    if (!p) return fmi2Error;
    snprintf(keep, sizeof keep, "%s", p->s[2]);
    memset(p->r, 0, sizeof p->r);
    memset(p->i, 0, sizeof p->i);
    memset(p->b, 0, sizeof p->b);
    memset(p->s, 0, sizeof p->s);
    snprintf(p->s[2], sizeof p->s[2], "%s", keep);
    p->r[3] = 1.0;
    p->r[4] = -1.0;
    p->i[4] = 1;
    p->time = p->start = p->last_successful = 0;
    p->stop_defined = p->terminated = p->initialized = 0;
    calculate(p);
    return fmi2OK;
}

#define GETTER(NAME, T, ARR, N)                                                                        \
    EXPORT fmi2Status NAME(fmi2Component c, const fmi2ValueReference vr[], size_t n, T value[]) {      \
        Probe *p = c;                                                                                  \
        size_t k;                                                                                      \
        if (!p || (n && (!vr || !value))) return fmi2Error;                                           \
        calculate(p);                                                                                  \
        for (k = 0; k < n; k++) {                                                                      \
            if (vr[k] >= N) { logf_(p, fmi2Error, #NAME ": unknown value reference %u", vr[k]); return fmi2Error; } \
            value[k] = p->ARR[vr[k]];                                                                  \
        }                                                                                              \
        return fmi2OK;                                                                                 \
    }
GETTER(fmi2GetReal, fmi2Real, r, NR)
GETTER(fmi2GetInteger, fmi2Integer, i, NI)
GETTER(fmi2GetBoolean, fmi2Boolean, b, NB)

EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
    Probe *p = c;
    size_t k;
    if (!p || (n && (!vr || !value))) return fmi2Error;
    calculate(p);
    for (k = 0; k < n; k++) {
        if (vr[k] >= NS) return fmi2Error;
        value[k] = p->s[vr[k]];
    }
    return fmi2OK;
}

/* Which references may be set: inputs always, parameters before the end of initialization. */
static int settable(Probe *p, char type, fmi2ValueReference vr) {
    switch (type) {
    case 'r': return vr == 1 || ((vr == 3 || vr == 4) && !p->initialized);
    case 'i': return vr == 1 || vr == 4 || (vr == 3 && !p->initialized);
    case 'b': return vr == 0;
    default: return vr == 0;
    }
}

#define SETTER(NAME, T, ARR, TYPE)                                                                     \
    EXPORT fmi2Status NAME(fmi2Component c, const fmi2ValueReference vr[], size_t n, const T value[]) {\
        Probe *p = c;                                                                                  \
        size_t k;                                                                                      \
        if (!p || (n && (!vr || !value))) return fmi2Error;                                           \
        for (k = 0; k < n; k++) {                                                                      \
            if (!settable(p, TYPE, vr[k])) { logf_(p, fmi2Error, #NAME ": value reference %u cannot be set now", vr[k]); return fmi2Error; } \
            p->ARR[vr[k]] = value[k];                                                                  \
        }                                                                                              \
        return fmi2OK;                                                                                 \
    }
SETTER(fmi2SetReal, fmi2Real, r, 'r')
SETTER(fmi2SetInteger, fmi2Integer, i, 'i')
SETTER(fmi2SetBoolean, fmi2Boolean, b, 'b')

EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
    Probe *p = c;
    size_t k;
    if (!p || (n && (!vr || !value))) return fmi2Error;
    for (k = 0; k < n; k++) {
        if (!settable(p, 's', vr[k]) || !value[k]) return fmi2Error;
        snprintf(p->s[vr[k]], sizeof p->s[0], "%s", value[k]);
    }
    return fmi2OK;
}

static fmi2Status unsupported(fmi2Component c, const char *what) {
    logf_(c, fmi2Error, "%s is not supported by this FMU", what);
    return fmi2Error;
}

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return unsupported(c, "fmi2GetFMUstate"); }
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)s; return unsupported(c, "fmi2SetFMUstate"); }
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return unsupported(c, "fmi2FreeFMUstate"); }
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)s; (void)n; return unsupported(c, "fmi2SerializedFMUstateSize"); }
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)s; (void)b; (void)n; return unsupported(c, "fmi2SerializeFMUstate"); }
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)b; (void)n; (void)s; return unsupported(c, "fmi2DeSerializeFMUstate"); }
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], const fmi2Real v[]) {
    (void)vr; (void)n; (void)o; (void)v;
    return unsupported(c, "fmi2SetRealInputDerivatives (canInterpolateInputs is false)");
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], fmi2Real v[]) {
    (void)vr; (void)n; (void)o; (void)v;
    return unsupported(c, "fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder is 0)");
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Probe *p = c;
    (void)no_prior;
    if (!p) return fmi2Error;
    if (p->terminated) {
        logf_(p, fmi2Error, "fmi2DoStep after the simulation terminated");
        return fmi2Error;
    }
    if (!(h > 0) || t < p->time - 1e-9 || t > p->time + 1e-9) {
        logf_(p, fmi2Error, "fmi2DoStep(%g, %g) at time %g", t, h, p->time);
        return fmi2Error;
    }
    if (p->stop_defined && t + h > p->stop + 1e-9 * (1 + p->stop)) {
        logf_(p, fmi2Error, "a step to %.17g passes the stop time %.17g", t + h, p->stop);
        return fmi2Error;
    }
    if (p->r[4] >= 0 && t + h > p->r[4] + 1e-12) {
        logf_(p, fmi2Discard, "the step to %g would pass discardAt = %g", t + h, p->r[4]);
        p->last_successful = t;
        return fmi2Discard;
    }
    p->r[2] += p->r[3] * p->r[1] * h;
    p->i[0] += 1;
    p->time = t + h;
    p->last_successful = p->time;
    calculate(p);
    if (p->i[3] > 0 && p->i[0] >= p->i[3]) {
        p->terminated = 1;
        logf_(p, fmi2Discard, "terminateSimulation after %d steps at t = %g", p->i[0], p->time);
        return fmi2Discard;
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep"); }

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *v) {
    if (!c || !v || s != fmi2DoStepStatus) return unsupported(c, "fmi2GetStatus of this kind");
    *v = fmi2OK;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *v) {
    Probe *p = c;
    if (!p || !v || s != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus of this kind");
    *v = p->last_successful;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *v) {
    (void)s; (void)v;
    return unsupported(c, "fmi2GetIntegerStatus");
}
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *v) {
    Probe *p = c;
    if (!p || !v || s != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus of this kind");
    *v = p->terminated;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *v) {
    (void)s; (void)v;
    return unsupported(c, "fmi2GetStringStatus");
}
