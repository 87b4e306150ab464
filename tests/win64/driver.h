/* The win64/linux64 test driver's shared declarations: the platform's library loader,
 * the FMI 2.0 types, the plan, the logger. driver.c holds the plan, the coupled runs, the
 * C-library probe and the benchmark; robustness.c the refused-call and fuzzing checks. */
#ifndef RAILVTI_WIN64_DRIVER_H
#define RAILVTI_WIN64_DRIVER_H
#define __USE_MINGW_ANSI_STDIO 1
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static inline library_t library_open(const char *path) { return LoadLibraryA(path); }
static inline void *library_symbol(library_t library, const char *name) {
    return (void *)GetProcAddress(library, name);
}
static inline double wall_seconds(void) {
    LARGE_INTEGER frequency, now;
    QueryPerformanceFrequency(&frequency);
    QueryPerformanceCounter(&now);
    return (double)now.QuadPart / (double)frequency.QuadPart;
}
#define PLATFORM "win64"
#else
#include <dlfcn.h>
#include <time.h>
typedef void *library_t;
static inline library_t library_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static inline void *library_symbol(library_t library, const char *name) { return dlsym(library, name); }
static inline double wall_seconds(void) {
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}
#define PLATFORM "linux64"
#endif

/* ---- FMI 2.0 types (fmi2TypesPlatform.h, fmi2FunctionTypes.h) ---------------------------- */
typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
    fmi2DoStepStatus,
    fmi2PendingStatus,
    fmi2LastSuccessfulTime,
    fmi2Terminated
} fmi2StatusKind;

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    const char *(*GetTypesPlatform)(void);
    const char *(*GetVersion)(void);
    fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const char *const *);
    fmi2Component (*Instantiate)(const char *, fmi2Type, const char *, const char *,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                  fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
    fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t,
                             const fmi2Integer *);
    fmi2Status (*SetBoolean)(fmi2Component, const fmi2ValueReference *, size_t,
                             const fmi2Boolean *);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*CancelStep)(fmi2Component);
    fmi2Status (*GetStatus)(fmi2Component, fmi2StatusKind, fmi2Status *);
    fmi2Status (*GetRealStatus)(fmi2Component, fmi2StatusKind, fmi2Real *);
    fmi2Status (*GetBooleanStatus)(fmi2Component, fmi2StatusKind, fmi2Boolean *);
} Api;

/* ---- the plan ---------------------------------------------------------------------------- */
#define MAX_FMUS 16
/* Variables of one FMU: a consist FMU declares some 40 per wheel (ThreeWagons: 12 wheels). */
#define MAX_VARS 2048
#define MAX_SCENARIOS 4
#define MAX_SETS 32
#define PATH_TEXT 1024

typedef struct {
    fmi2ValueReference vr;
    char type; /* R, I, B */
    char causality[24];
    char name[128];
} Var;

typedef struct {
    char id[64], guid[128], binary[PATH_TEXT], uri[PATH_TEXT];
    /* Built by the binary from its resources (a consist file's FMU): it needs a resource
     * location that holds them, where the others need none. */
    int from_resources;
    library_t library;
    Api api;
    Var vars[MAX_VARS];
    int nvars;
    int outputs[MAX_VARS], noutputs; /* indices into vars: Real outputs */
    int inputs[MAX_VARS], ninputs;   /* Real inputs */
} Fmu;

typedef struct {
    char name[32];
    double stop;
    char set_name[MAX_SETS][128];
    double set_value[MAX_SETS];
    int nsets;
} Scenario;

extern Fmu fmus[MAX_FMUS];
extern int nfmus;
extern Scenario scenarios[MAX_SCENARIOS];
extern int nscenarios;
extern int failures; /* checks failed so far (CHECK counts them) */
extern int verbose;  /* DRIVER_VERBOSE: echo every log message */

#define CHECK(condition, ...)                                                                \
    do {                                                                                     \
        if (!(condition)) {                                                                  \
            failures++;                                                                      \
            fprintf(stderr, "FAILED (%s:%d, %s): ", __FILE__, __LINE__, PLATFORM);           \
            fprintf(stderr, __VA_ARGS__);                                                    \
            fprintf(stderr, "\n");                                                           \
        }                                                                                    \
    } while (0)

/* ---- the logger: a real C variadic function that formats as a host does ------------------ */
typedef struct {
    int messages, warnings, errors;
    char last[2048];
} Log;

void logger(void *environment, const char *instance, fmi2Status status, const char *category,
            const char *format, ...);
/* An instance of `fmu` with this driver's callbacks logging into `log`. */
fmi2Component instantiate(const Fmu *fmu, const char *name, Log *log);
/* xorshift64*: the same sequence on every platform. */
uint64_t next_random(void);
/* Refused arguments, calls in the wrong state, fuzzed states (robustness.c). */
void robust_fmu(const Fmu *fmu, const Fmu *other);

#endif
