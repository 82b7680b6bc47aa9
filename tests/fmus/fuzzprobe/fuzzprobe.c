/* FuzzProbe: a small FMI 2.0 co-simulation FMU that keeps every rule the oracle of
 * fmi_master::fuzz checks (the state machine, the error latch, FMU states with a checksum,
 * stale and double frees refused, outputs finite and in range), so that the fuzzer's negative
 * controls can break one rule at a time (tests/tests/fuzz.rs). Each -D flag builds
 * one fault:
 *   FAULT_SEQUENCE  fmi2DoStep is served in every state (before initialization, after
 *                   fmi2Terminate, in the Error state) and returns fmi2OK
 *   FAULT_NAN       a step makes y NaN and returns fmi2OK
 *   FAULT_SLOW      the 100th step of the library sleeps 200 ms
 *   FAULT_STATE     fmi2DeSerializeFMUstate does not check the checksum
 *   FAULT_RANGE     fmi2GetReal reports y offset by 10, beyond its declared max 1
 * Model: y' = (u - y) / T, solved exactly over each step; u and y in [-1, 1].
 * Instances and states live in static pools, used round-robin, so a freed handle is not
 * reused soon and a stale one is recognized without reading freed memory. One thread per
 * loaded library. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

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
#define GUID "{3f0c9d4e-fuzz-probe-1}"

enum { INSTANTIATED, INIT, STEP, TERMINATED, ERROR, NSTATES };
static const char *const STATE_NAME[NSTATES] = {"Instantiated", "InitializationMode", "StepComplete",
                                                "Terminated", "Error"};
#define B(s) (1u << (s))
#define ANY (B(INSTANTIATED) | B(INIT) | B(STEP) | B(TERMINATED) | B(ERROR))
#define GET (B(INIT) | B(STEP) | B(TERMINATED) | B(ERROR))
#define SET (B(INSTANTIATED) | B(INIT) | B(STEP))

/* Everything an FMU state holds. */
typedef struct {
    int32_t st, n, has_stop, pad;
    double time, stop, u, y, T;
} Model;

typedef struct {
    int live;
    fmi2CallbackFunctions cb;
    char name[64];
    Model m;
} Probe;

typedef struct {
    int live;
    Model m;
} Slot;

#define NPROBES 64
#define NSLOTS 1024
static Probe probes[NPROBES];
static Slot slots[NSLOTS];
static unsigned next_probe, next_slot;

static void logf_(Probe *p, fmi2Status st, const char *fmt, ...) {
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (p->cb.logger) p->cb.logger(p->cb.componentEnvironment, p->name, st, "logStatusError", "%s", msg);
}

/* A live instance of this library, or NULL (never dereferences a foreign pointer). */
static Probe *probe(fmi2Component c) {
    uintptr_t a = (uintptr_t)c, base = (uintptr_t)probes;
    if (a < base || a >= base + sizeof probes || (a - base) % sizeof(Probe)) return NULL;
    return probes[(a - base) / sizeof(Probe)].live ? &probes[(a - base) / sizeof(Probe)] : NULL;
}

static Slot *slot(fmi2FMUstate s) {
    uintptr_t a = (uintptr_t)s, base = (uintptr_t)slots;
    if (a < base || a >= base + sizeof slots || (a - base) % sizeof(Slot)) return NULL;
    return slots[(a - base) / sizeof(Slot)].live ? &slots[(a - base) / sizeof(Slot)] : NULL;
}

/* Whether the call is allowed now; if not it is refused and changes nothing. */
static int allowed(Probe *p, unsigned mask, const char *fn) {
    if (mask & B(p->m.st)) return 1;
    logf_(p, fmi2Error, "%s: illegal call sequence in state %s", fn, STATE_NAME[p->m.st]);
    return 0;
}

/* Any other error latches the Error state. */
static fmi2Status fail(Probe *p, const char *fmt, ...) {
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    logf_(p, fmi2Error, "%s", msg);
    p->m.st = ERROR;
    return fmi2Error;
}

static void defaults(Model *m) {
    memset(m, 0, sizeof *m);
    m->st = INSTANTIATED;
    m->T = 0.1;
}

static int in(double x, double lo, double hi) { return x >= lo && x <= hi; }

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
    (void)on; (void)n; (void)cats;
    return probe(c) ? fmi2OK : fmi2Error;
}

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                                     const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    unsigned k;
    (void)resources; (void)visible; (void)logging;
    if (!cb || !name || type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) return NULL;
    for (k = 0; k < NPROBES; k++) {
        Probe *p = &probes[(next_probe + k) % NPROBES];
        if (p->live) continue;
        next_probe = (next_probe + k + 1) % NPROBES;
        memset(p, 0, sizeof *p);
        p->live = 1;
        p->cb = *cb;
        snprintf(p->name, sizeof p->name, "%s", name);
        defaults(&p->m);
        return p;
    }
    return NULL;
}

EXPORT void fmi2FreeInstance(fmi2Component c) {
    Probe *p = probe(c);
    if (p) p->live = 0;
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol, fmi2Real start,
                                      fmi2Boolean stop_defined, fmi2Real stop) {
    Probe *p = probe(c);
    (void)tol_defined; (void)tol;
    if (!p) return fmi2Error;
    if (!allowed(p, B(INSTANTIATED), "fmi2SetupExperiment")) return fmi2Error;
    if (!in(start, 0, 1000)) return fail(p, "fmi2SetupExperiment: startTime %g is not in [0, 1000]", start);
    if (stop_defined && !(stop >= start && isfinite(stop)))
        return fail(p, "fmi2SetupExperiment: stopTime %g is before startTime %g", stop, start);
    p->m.time = start;
    p->m.has_stop = stop_defined != 0;
    p->m.stop = stop_defined ? stop : 0;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Probe *p = probe(c);
    if (!p || !allowed(p, B(INSTANTIATED), "fmi2EnterInitializationMode")) return fmi2Error;
    p->m.st = INIT;
    return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Probe *p = probe(c);
    if (!p || !allowed(p, B(INIT), "fmi2ExitInitializationMode")) return fmi2Error;
    p->m.st = STEP;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    Probe *p = probe(c);
    if (!p || !allowed(p, B(STEP), "fmi2Terminate")) return fmi2Error;
    p->m.st = TERMINATED;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Probe *p = probe(c);
    if (!p) return fmi2Error;
    defaults(&p->m);
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    Probe *p = probe(c);
    size_t k;
    if (!p || !allowed(p, GET, "fmi2GetReal")) return fmi2Error;
    if (n && (!vr || !value)) return fail(p, "fmi2GetReal: a null pointer");
    for (k = 0; k < n; k++) {
        switch (vr[k]) {
        case 0: value[k] = p->m.u; break;
#ifdef FAULT_RANGE
        case 1: value[k] = p->m.y + 10; break;
#else
        case 1: value[k] = p->m.y; break;
#endif
        case 2: value[k] = p->m.T; break;
        default: return fail(p, "fmi2GetReal: unknown value reference %u", vr[k]);
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
    Probe *p = probe(c);
    size_t k;
    if (!p || !allowed(p, GET, "fmi2GetInteger")) return fmi2Error;
    if (n && (!vr || !value)) return fail(p, "fmi2GetInteger: a null pointer");
    for (k = 0; k < n; k++) {
        if (vr[k] != 0) return fail(p, "fmi2GetInteger: unknown value reference %u", vr[k]);
        value[k] = p->m.n;
    }
    return fmi2OK;
}

/* No Boolean or String variables: any reference is unknown. */
static fmi2Status none(fmi2Component c, unsigned mask, const char *fn, size_t n) {
    Probe *p = probe(c);
    if (!p || !allowed(p, mask, fn)) return fmi2Error;
    return n ? fail(p, "%s: this FMU has no such variable", fn) : fmi2OK;
}

EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
    (void)vr; (void)value;
    return none(c, GET, "fmi2GetBoolean", n);
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
    (void)vr; (void)value;
    return none(c, GET, "fmi2GetString", n);
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) {
    (void)vr; (void)value;
    return none(c, SET, "fmi2SetBoolean", n);
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
    (void)vr; (void)value;
    return none(c, SET, "fmi2SetString", n);
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]) {
    (void)vr; (void)value;
    return none(c, SET, "fmi2SetInteger (the only Integer is an output)", n);
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    Probe *p = probe(c);
    size_t k;
    if (!p || !allowed(p, SET, "fmi2SetReal")) return fmi2Error;
    if (n && (!vr || !value)) return fail(p, "fmi2SetReal: a null pointer");
    for (k = 0; k < n; k++) {
        double x = value[k];
        if (vr[k] == 0 && in(x, -1, 1)) {
            p->m.u = x;
        } else if (vr[k] == 2 && in(x, 1e-3, 100) && p->m.st != STEP) {
            p->m.T = x;
        } else {
            return fail(p, "fmi2SetReal: value reference %u cannot be set to %g now", vr[k], x);
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Probe *p = probe(c);
    (void)no_prior;
    if (!p) return fmi2Error;
#ifndef FAULT_SEQUENCE
    if (!allowed(p, B(STEP), "fmi2DoStep")) return fmi2Error;
#endif
    if (!(h > 0 && h <= 1000)) return fail(p, "fmi2DoStep: communicationStepSize %g is not in (0, 1000]", h);
    if (!(fabs(t - p->m.time) <= 1e-9 * (1 + fabs(p->m.time))))
        return fail(p, "fmi2DoStep: currentCommunicationPoint %g is not the time %g", t, p->m.time);
    if (p->m.has_stop && t + h > p->m.stop + 1e-9 * (1 + fabs(p->m.stop)))
        return fail(p, "fmi2DoStep: a step to %g passes the stop time %g", t + h, p->m.stop);
    p->m.y = p->m.u + (p->m.y - p->m.u) * exp(-h / p->m.T);
#ifdef FAULT_NAN
    p->m.y = NAN;
#endif
#ifdef FAULT_SLOW
    {
        static unsigned steps;
        struct timespec d = {0, 200000000};
        if (++steps == 100) nanosleep(&d, NULL);
    }
#endif
    p->m.time = t + h;
    p->m.n += 1;
    return fmi2OK;
}

EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
    Probe *p = probe(c);
    if (p) logf_(p, fmi2Error, "fmi2CancelStep: not supported (steps are synchronous)");
    return fmi2Error;
}

/* Status queries: steps are synchronous, so there is no status to report. */
EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *v) {
    (void)s; (void)v;
    return probe(c) ? fmi2Discard : fmi2Error;
}
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *v) {
    (void)s; (void)v;
    return probe(c) ? fmi2Discard : fmi2Error;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *v) {
    (void)s; (void)v;
    return probe(c) ? fmi2Discard : fmi2Error;
}
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *v) {
    (void)s; (void)v;
    return probe(c) ? fmi2Discard : fmi2Error;
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *v) {
    (void)s; (void)v;
    return probe(c) ? fmi2Discard : fmi2Error;
}

EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer o[], const fmi2Real v[]) {
    Probe *p = probe(c);
    (void)vr; (void)n; (void)o; (void)v;
    if (!p || !allowed(p, B(INIT) | B(STEP), "fmi2SetRealInputDerivatives")) return fmi2Error;
    return fail(p, "fmi2SetRealInputDerivatives: canInterpolateInputs is false");
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer o[], fmi2Real v[]) {
    Probe *p = probe(c);
    (void)vr; (void)n; (void)o; (void)v;
    if (p) logf_(p, fmi2Error, "fmi2GetRealOutputDerivatives: maxOutputDerivativeOrder is 0");
    return fmi2Error;
}
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                               fmi2Real dz[]) {
    Probe *p = probe(c);
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    if (p) logf_(p, fmi2Error, "fmi2GetDirectionalDerivative: not provided");
    return fmi2Error;
}

/* ---- FMU states ---- */

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) {
    Probe *p = probe(c);
    unsigned k;
    if (!p) return fmi2Error;
    if (!s) return fail(p, "fmi2GetFMUstate: a null pointer");
    if (*s) {
        Slot *old = slot(*s);
        if (!old) return fail(p, "fmi2GetFMUstate: not a live state");
        old->m = p->m;
        return fmi2OK;
    }
    for (k = 0; k < NSLOTS; k++) {
        Slot *q = &slots[(next_slot + k) % NSLOTS];
        if (q->live) continue;
        next_slot = (next_slot + k + 1) % NSLOTS;
        q->live = 1;
        q->m = p->m;
        *s = q;
        return fmi2OK;
    }
    return fail(p, "fmi2GetFMUstate: too many states");
}

EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    Probe *p = probe(c);
    Slot *q = slot(s);
    if (!p) return fmi2Error;
    if (!q) return fail(p, "fmi2SetFMUstate: not a live state");
    p->m = q->m;
    return fmi2OK;
}

EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) {
    Probe *p = probe(c);
    Slot *q;
    if (!p) return fmi2Error;
    if (!s || !*s) return fmi2OK;
    q = slot(*s);
    if (!q) {
        /* The host's error: refused, no Error latch. */
        logf_(p, fmi2Error, "fmi2FreeFMUstate: not a live state");
        return fmi2Error;
    }
    q->live = 0;
    *s = NULL;
    return fmi2OK;
}

/* Serialized: magic, payload length, FNV-1a checksum of the payload, payload (a Model). */
#define MAGIC "FZPRST01"
#define HEADER 24
#define SIZE (HEADER + sizeof(Model))

static uint64_t fnv1a(const unsigned char *b, size_t n) {
    uint64_t h = 0xcbf29ce484222325u;
    size_t k;
    for (k = 0; k < n; k++) h = (h ^ b[k]) * 0x100000001b3u;
    return h;
}

EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    Probe *p = probe(c);
    if (!p) return fmi2Error;
    if (!slot(s) || !n) return fail(p, "fmi2SerializedFMUstateSize: not a live state");
    *n = SIZE;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    Probe *p = probe(c);
    Slot *q = slot(s);
    uint64_t len = sizeof(Model), sum;
    if (!p) return fmi2Error;
    if (!q || !b || n < SIZE) return fail(p, "fmi2SerializeFMUstate: not a live state, or a buffer too small");
    sum = fnv1a((const unsigned char *)&q->m, sizeof(Model));
    memcpy(b, MAGIC, 8);
    memcpy(b + 8, &len, 8);
    memcpy(b + 16, &sum, 8);
    memcpy(b + HEADER, &q->m, sizeof(Model));
    return fmi2OK;
}

EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    Probe *p = probe(c);
    Model m;
    uint64_t len, sum;
    if (!p) return fmi2Error;
    if (!b || !s || n != SIZE || memcmp(b, MAGIC, 8) != 0)
        return fail(p, "fmi2DeSerializeFMUstate: not a state of this FMU (size or header)");
    memcpy(&len, b + 8, 8);
    memcpy(&sum, b + 16, 8);
    memcpy(&m, b + HEADER, sizeof m);
#ifndef FAULT_STATE
    if (len != sizeof(Model) || sum != fnv1a((const unsigned char *)(b + HEADER), sizeof m))
        return fail(p, "fmi2DeSerializeFMUstate: the checksum does not match (corrupted)");
#endif
    if (!in(m.st, 0, NSTATES - 1) || m.n < 0 || !in(m.has_stop, 0, 1) || m.pad != 0 || !in(m.time, 0, 1e12) ||
        !isfinite(m.stop) || !in(m.u, -1, 1) || !in(m.y, -1, 1) || !in(m.T, 1e-3, 100))
        return fail(p, "fmi2DeSerializeFMUstate: a value is out of range");
    if (*s) {
        Slot *old = slot(*s);
        if (!old) return fail(p, "fmi2DeSerializeFMUstate: not a live state");
        old->m = m;
        return fmi2OK;
    }
    if (fmi2GetFMUstate(c, s) != fmi2OK) return fmi2Error;
    slot(*s)->m = m;
    return fmi2OK;
}
