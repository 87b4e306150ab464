/* Life-cycle leak driver for valgrind: dlopens an FMU binary and runs CYCLES complete
 * instantiate / set up / initialize / step / get / FMU state / serialize / free cycles on a
 * small track, with one failing step and one refused call per cycle so that the error paths
 * (log messages, error state, reset) are exercised too.
 *
 * usage: cycle <path/to/VehicleTrack.so> <GUID> <resource-uri> [cycles]
 * exit status: 0 ok, 2 usage or load error, 3 an FMI call did not return what it should.
 *
 * The logger is a real C variadic function that formats with vsnprintf, as a host would.
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status; /* 0 OK, 3 Error */

typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static unsigned long messages;

static void logger(void *env, const char *name, int status, const char *category,
                   const char *format, ...) {
    char text[4096];
    va_list args;
    (void)env, (void)name, (void)status, (void)category;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    messages++;
}

/* Declares `name` as a pointer to the exported function of that name. */
#define LOAD(ret, name, args)                                              \
    ret(*name) args = (ret(*) args)dlsym(lib, #name);                      \
    if (!name) {                                                           \
        fprintf(stderr, "missing symbol %s\n", #name);                     \
        return 2;                                                          \
    }

#define EXPECT(call, status)                                               \
    do {                                                                   \
        int got_ = (call);                                                 \
        if (got_ != (status)) {                                            \
            fprintf(stderr, "cycle %d: %s returned %d, expected %d\n", cycle, #call, got_, \
                    (status));                                             \
            return 3;                                                      \
        }                                                                  \
    } while (0)

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s <binary.so> <GUID> <resource-uri> [cycles]\n", argv[0]);
        return 2;
    }
    int cycles = argc > 4 ? atoi(argv[4]) : 20;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    LOAD(fmi2Component, fmi2Instantiate,
         (const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int))
    LOAD(void, fmi2FreeInstance, (fmi2Component))
    LOAD(fmi2Status, fmi2SetupExperiment, (fmi2Component, int, double, double, int, double))
    LOAD(fmi2Status, fmi2EnterInitializationMode, (fmi2Component))
    LOAD(fmi2Status, fmi2ExitInitializationMode, (fmi2Component))
    LOAD(fmi2Status, fmi2Terminate, (fmi2Component))
    LOAD(fmi2Status, fmi2Reset, (fmi2Component))
    LOAD(fmi2Status, fmi2SetReal, (fmi2Component, const fmi2ValueReference *, size_t, const double *))
    LOAD(fmi2Status, fmi2SetInteger, (fmi2Component, const fmi2ValueReference *, size_t, const int *))
    LOAD(fmi2Status, fmi2GetReal, (fmi2Component, const fmi2ValueReference *, size_t, double *))
    LOAD(fmi2Status, fmi2DoStep, (fmi2Component, double, double, int))
    LOAD(fmi2Status, fmi2GetFMUstate, (fmi2Component, fmi2FMUstate *))
    LOAD(fmi2Status, fmi2SetFMUstate, (fmi2Component, fmi2FMUstate))
    LOAD(fmi2Status, fmi2FreeFMUstate, (fmi2Component, fmi2FMUstate *))
    LOAD(fmi2Status, fmi2SerializedFMUstateSize, (fmi2Component, fmi2FMUstate, size_t *))
    LOAD(fmi2Status, fmi2SerializeFMUstate, (fmi2Component, fmi2FMUstate, char *, size_t))
    LOAD(fmi2Status, fmi2DeSerializeFMUstate, (fmi2Component, const char *, size_t, fmi2FMUstate *))
    LOAD(fmi2Status, fmi2SetDebugLogging, (fmi2Component, int, size_t, const char *const *))

    /* VehicleTrack value references, from modelDescription.xml (run.sh passes them). */
    const fmi2ValueReference vr_counts[] = {VR_SLEEPER_COUNT, VR_MODE_COUNT, VR_MONITOR};
    const int counts[] = {10, 10, 5};
    const fmi2ValueReference vr_position = VR_POSITION, vr_speed = VR_SPEED;
    const fmi2ValueReference vr_out[] = {VR_FRONT_FORCE, VR_REAR_FORCE, VR_PAD_FORCE};
    const double position = 3.0, fast = 100.0, slow = 10.0;
    const char *all[] = {"logAll"};
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    double out[3], total = 0.0;

    for (int cycle = 0; cycle < cycles; cycle++) {
        char name[32];
        snprintf(name, sizeof name, "cycle%%s%d", cycle); /* a '%' in the name on purpose */
        fmi2Component c = fmi2Instantiate(name, 1, argv[2], argv[3], &callbacks, 0, cycle % 2);
        if (!c) {
            fprintf(stderr, "cycle %d: fmi2Instantiate returned NULL\n", cycle);
            return 3;
        }
        EXPECT(fmi2SetDebugLogging(c, 1, 1, all), 0);
        EXPECT(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        EXPECT(fmi2SetInteger(c, vr_counts, 3, counts), 0);
        EXPECT(fmi2SetReal(c, &vr_position, 1, &position), 0);
        EXPECT(fmi2EnterInitializationMode(c), 0);
        EXPECT(fmi2ExitInitializationMode(c), 0);
        double t = 0.0;
        for (int k = 0; k < 5; k++, t += 1e-3) EXPECT(fmi2DoStep(c, t, 1e-3, 1), 0);
        EXPECT(fmi2GetReal(c, vr_out, 3, out), 0);
        total += out[0];

        fmi2FMUstate state = NULL, copy = NULL;
        size_t size = 0;
        EXPECT(fmi2GetFMUstate(c, &state), 0);
        EXPECT(fmi2GetFMUstate(c, &state), 0); /* overwrite in place */
        EXPECT(fmi2SerializedFMUstateSize(c, state, &size), 0);
        char *bytes = malloc(size);
        EXPECT(fmi2SerializeFMUstate(c, state, bytes, size), 0);
        EXPECT(fmi2DeSerializeFMUstate(c, bytes, size, &copy), 0);
        bytes[size / 2] ^= 0x55; /* a corrupted buffer is refused, nothing allocated */
        fmi2FMUstate refused = NULL;
        EXPECT(fmi2DeSerializeFMUstate(c, bytes, size, &refused), 3);
        free(bytes);

        /* An error: a step of 1000 s, beyond the RK4 steps one call may take; then back with
           the saved state. */
        EXPECT(fmi2SetReal(c, &vr_speed, 1, &fast), 0);
        EXPECT(fmi2DoStep(c, t, 1e3, 1), 3);
        EXPECT(fmi2DoStep(c, t, 1e-3, 1), 3); /* not allowed in the error state */
        EXPECT(fmi2SetFMUstate(c, copy), 0);
        EXPECT(fmi2SetReal(c, &vr_speed, 1, &slow), 0);
        EXPECT(fmi2DoStep(c, t, 1e-3, 1), 0);
        EXPECT(fmi2FreeFMUstate(c, &state), 0);
        /* States may outlive a reset of their instance (they are the host's to free): */
        if (cycle % 3 == 0) EXPECT(fmi2FreeFMUstate(c, &copy), 0);
        EXPECT(fmi2Reset(c), 0);
        if (copy) EXPECT(fmi2FreeFMUstate(c, &copy), 0);
        if (cycle % 2) {
            EXPECT(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
            EXPECT(fmi2SetInteger(c, vr_counts, 3, counts), 0);
            EXPECT(fmi2EnterInitializationMode(c), 0);
            EXPECT(fmi2ExitInitializationMode(c), 3); /* front wheel at 10 m on a 6.6 m rail */
        } else {
            EXPECT(fmi2Terminate(c), 3); /* not allowed in instantiated */
        }
        fmi2FreeInstance(c);
    }
    fmi2FreeInstance(NULL);
    if (dlclose(lib) != 0) {
        fprintf(stderr, "dlclose: %s\n", dlerror());
        return 2;
    }
    printf("%d cycles, %lu log messages, mean front contact force %.1f N\n", cycles, messages,
           total / cycles);
    return 0;
}
