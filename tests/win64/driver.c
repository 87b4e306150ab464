/* A small FMI 2.0 co-simulation master in portable C, built twice from this one source: with
 * mingw-w64 for win64 (run under Wine on binaries/win64/<id>.dll) and with the host's gcc for
 * linux64 (on binaries/linux64/<id>.so), so that the two binaries of every FMU are driven by
 * the same calls in the same order and their results can be compared bit for bit.
 *
 *   driver lifecycle PLAN OUT [h]   every FMU of PLAN through its whole life cycle, twice at
 *                                   once (the plan's two scenarios, two instances of each FMU);
 *                                   several FMUs in PLAN are coupled by variable name
 *                                   (Gauss-Seidel, in plan order); writes every communication
 *                                   point of every output to OUT as IEEE 754 bits
 *   driver robust PLAN              refused arguments, calls in the wrong state, fuzzed
 *                                   serialized states, on every FMU of PLAN
 *   driver bench PLAN ROUNDS [h]    the first scenario ROUNDS times, wall time of each round
 *   driver libm OUT                 sin, cos, tan, exp, pow of fixed arguments, as raw bits
 *
 * PLAN (tests/win64/plan.py writes it from the FMUs' modelDescription.xml), tab-separated:
 *   fmu <modelIdentifier> <guid> <binary path> <resource URI>
 *   var <valueReference> <R|I|B> <causality> <name>       (of the fmu line above)
 *   scenario <name> <stop time>
 *   set <variable name> <value>                            (of the scenario line above)
 *
 * Exit status: 0 all checks passed, 1 a check failed, 2 usage, plan or load error.
 */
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
static library_t library_open(const char *path) { return LoadLibraryA(path); }
static void *library_symbol(library_t library, const char *name) {
    return (void *)GetProcAddress(library, name);
}
static double wall_seconds(void) {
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
static library_t library_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *library_symbol(library_t library, const char *name) { return dlsym(library, name); }
static double wall_seconds(void) {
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
#define MAX_FMUS 8
#define MAX_VARS 512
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

static Fmu fmus[MAX_FMUS];
static int nfmus;
static Scenario scenarios[MAX_SCENARIOS];
static int nscenarios;
static int failures;

#define CHECK(condition, ...)                                                                \
    do {                                                                                     \
        if (!(condition)) {                                                                  \
            failures++;                                                                      \
            fprintf(stderr, "FAILED (%s:%d, %s): ", __FILE__, __LINE__, PLATFORM);           \
            fprintf(stderr, __VA_ARGS__);                                                    \
            fprintf(stderr, "\n");                                                           \
        }                                                                                    \
    } while (0)

/* Fields of a tab-separated line, in place. */
static int split_tabs(char *line, char **fields, int max) {
    int n = 0;
    line[strcspn(line, "\r\n")] = 0;
    while (n < max) {
        fields[n++] = line;
        char *tab = strchr(line, '\t');
        if (!tab) break;
        *tab = 0;
        line = tab + 1;
    }
    return n;
}

static void copy_text(char *to, size_t size, const char *from) {
    snprintf(to, size, "%s", from);
}

static int load_symbols(Fmu *fmu) {
    struct { void **slot; const char *name; } table[] = {
#define SYMBOL(name) {(void **)&fmu->api.name, "fmi2" #name}
        SYMBOL(GetTypesPlatform), SYMBOL(GetVersion), SYMBOL(SetDebugLogging),
        SYMBOL(Instantiate), SYMBOL(FreeInstance), SYMBOL(SetupExperiment),
        SYMBOL(EnterInitializationMode), SYMBOL(ExitInitializationMode), SYMBOL(Terminate),
        SYMBOL(Reset), SYMBOL(GetReal), SYMBOL(GetInteger), SYMBOL(GetBoolean), SYMBOL(SetReal),
        SYMBOL(SetInteger), SYMBOL(SetBoolean), SYMBOL(GetFMUstate), SYMBOL(SetFMUstate),
        SYMBOL(FreeFMUstate), SYMBOL(SerializedFMUstateSize), SYMBOL(SerializeFMUstate),
        SYMBOL(DeSerializeFMUstate), SYMBOL(DoStep), SYMBOL(CancelStep), SYMBOL(GetStatus),
        SYMBOL(GetRealStatus), SYMBOL(GetBooleanStatus),
#undef SYMBOL
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        *table[i].slot = library_symbol(fmu->library, table[i].name);
        if (!*table[i].slot) {
            fprintf(stderr, "%s: %s does not export %s\n", fmu->id, fmu->binary, table[i].name);
            return 0;
        }
    }
    return 1;
}

static int read_plan(const char *path) {
    FILE *file = fopen(path, "r");
    if (!file) {
        fprintf(stderr, "cannot open plan %s\n", path);
        return 0;
    }
    char line[4 * PATH_TEXT];
    char *f[6];
    while (fgets(line, sizeof line, file)) {
        int n = split_tabs(line, f, 6);
        if (!strcmp(f[0], "fmu") && n == 5 && nfmus < MAX_FMUS) {
            Fmu *fmu = &fmus[nfmus++];
            copy_text(fmu->id, sizeof fmu->id, f[1]);
            copy_text(fmu->guid, sizeof fmu->guid, f[2]);
            copy_text(fmu->binary, sizeof fmu->binary, f[3]);
            copy_text(fmu->uri, sizeof fmu->uri, f[4]);
        } else if (!strcmp(f[0], "var") && n == 5 && nfmus > 0) {
            Fmu *fmu = &fmus[nfmus - 1];
            if (fmu->nvars == MAX_VARS) continue;
            Var *var = &fmu->vars[fmu->nvars];
            var->vr = (fmi2ValueReference)strtoul(f[1], NULL, 10);
            var->type = f[2][0];
            copy_text(var->causality, sizeof var->causality, f[3]);
            copy_text(var->name, sizeof var->name, f[4]);
            if (var->type == 'R' && !strcmp(var->causality, "output"))
                fmu->outputs[fmu->noutputs++] = fmu->nvars;
            if (var->type == 'R' && !strcmp(var->causality, "input"))
                fmu->inputs[fmu->ninputs++] = fmu->nvars;
            fmu->nvars++;
        } else if (!strcmp(f[0], "scenario") && n == 3 && nscenarios < MAX_SCENARIOS) {
            Scenario *s = &scenarios[nscenarios++];
            copy_text(s->name, sizeof s->name, f[1]);
            s->stop = strtod(f[2], NULL);
        } else if (!strcmp(f[0], "set") && n == 3 && nscenarios > 0) {
            Scenario *s = &scenarios[nscenarios - 1];
            if (s->nsets == MAX_SETS) continue;
            copy_text(s->set_name[s->nsets], sizeof s->set_name[0], f[1]);
            s->set_value[s->nsets++] = strtod(f[2], NULL);
        } else if (f[0][0] && f[0][0] != '#') {
            fprintf(stderr, "plan %s: cannot read the line starting \"%s\"\n", path, f[0]);
            fclose(file);
            return 0;
        }
    }
    fclose(file);
    for (int i = 0; i < nfmus; i++) {
        fmus[i].library = library_open(fmus[i].binary);
        if (!fmus[i].library) {
#ifdef _WIN32
            fprintf(stderr, "LoadLibrary %s failed: error %lu\n", fmus[i].binary,
                    (unsigned long)GetLastError());
#else
            fprintf(stderr, "dlopen: %s\n", dlerror());
#endif
            return 0;
        }
        if (!load_symbols(&fmus[i])) return 0;
    }
    return nfmus > 0;
}

static const Var *find_var(const Fmu *fmu, const char *name) {
    for (int i = 0; i < fmu->nvars; i++)
        if (!strcmp(fmu->vars[i].name, name)) return &fmu->vars[i];
    return NULL;
}

/* ---- the logger: a real C variadic function that formats as a host does ------------------ */
typedef struct {
    int messages, warnings, errors;
    char last[2048];
} Log;

static int verbose;

static void logger(void *environment, const char *instance, fmi2Status status,
                   const char *category, const char *format, ...) {
    Log *log = environment;
    va_list args;
    va_start(args, format);
    vsnprintf(log->last, sizeof log->last, format, args);
    va_end(args);
    log->messages++;
    if (status == fmi2Warning || status == fmi2Discard) log->warnings++;
    if (status >= fmi2Error) log->errors++;
    if (verbose || status != fmi2OK)
        fprintf(stderr, "  [%s %s %d] %s\n", instance ? instance : "(null)",
                category ? category : "(null)", (int)status, log->last);
}

static fmi2Component instantiate(const Fmu *fmu, const char *name, Log *log) {
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, log};
    /* The structure is the caller's: the FMU must have copied it (FMI 2.0 §2.1.5). */
    fmi2Component c =
        fmu->api.Instantiate(name, fmi2CoSimulation, fmu->guid, fmu->uri, &callbacks, 0, 0);
    memset(&callbacks, 0xA5, sizeof callbacks);
    return c;
}

static uint64_t bits_of(double value) {
    uint64_t bits;
    memcpy(&bits, &value, sizeof bits);
    return bits;
}

/* ---- one coupled run: an instance of every FMU, inputs fed from outputs of equal name ---- */
typedef struct {
    const Scenario *scenario;
    fmi2Component c[MAX_FMUS];
    Log log[MAX_FMUS];
    double outputs[MAX_FMUS][MAX_VARS]; /* the latest Real outputs of each FMU */
    int feed_fmu[MAX_FMUS][MAX_VARS];   /* for each Real input: the FMU whose output feeds it */
    int feed_output[MAX_FMUS][MAX_VARS];
    double time, h;
    long steps;
} Run;

static int status_ok(fmi2Status status) { return status == fmi2OK; }

static void connect_by_name(Run *run) {
    for (int i = 0; i < nfmus; i++)
        for (int k = 0; k < fmus[i].ninputs; k++) {
            run->feed_fmu[i][k] = -1;
            const char *name = fmus[i].vars[fmus[i].inputs[k]].name;
            for (int j = 0; j < nfmus; j++) {
                if (j == i) continue;
                for (int m = 0; m < fmus[j].noutputs; m++)
                    if (!strcmp(fmus[j].vars[fmus[j].outputs[m]].name, name)) {
                        run->feed_fmu[i][k] = j;
                        run->feed_output[i][k] = m;
                    }
            }
        }
}

static int get_outputs(Run *run, int i) {
    fmi2ValueReference vrs[MAX_VARS];
    for (int m = 0; m < fmus[i].noutputs; m++) vrs[m] = fmus[i].vars[fmus[i].outputs[m]].vr;
    fmi2Status status =
        fmus[i].api.GetReal(run->c[i], vrs, (size_t)fmus[i].noutputs, run->outputs[i]);
    CHECK(status_ok(status), "%s %s: fmi2GetReal of the outputs returned %d", fmus[i].id,
          run->scenario->name, (int)status);
    return status_ok(status);
}

/* Instantiate (when c is NULL) or after a reset: set up, set the scenario, initialize. */
static int start_run(Run *run, int tag) {
    int ok = 1;
    for (int i = 0; i < nfmus; i++) {
        const Fmu *fmu = &fmus[i];
        if (!run->c[i]) {
            char name[256];
            /* A '%' in the instance name: it must reach the logger as data, not as format. */
            snprintf(name, sizeof name, "%.60s-%.30s-%%s-%d", fmu->id, run->scenario->name, tag);
            run->c[i] = instantiate(fmu, name, &run->log[i]);
            CHECK(run->c[i] != NULL, "%s: fmi2Instantiate returned NULL", fmu->id);
            if (!run->c[i]) return 0;
            /* Warnings and errors reach the logger (errors always do); events stay off. */
            const char *categories[] = {"logStatusWarning", "logStatusError"};
            fmi2Status s = fmu->api.SetDebugLogging(run->c[i], 1, 2, categories);
            CHECK(status_ok(s), "%s: fmi2SetDebugLogging returned %d", fmu->id, (int)s);
        }
        fmi2Status s = fmu->api.SetupExperiment(run->c[i], 0, 0.0, 0.0, 1, run->scenario->stop);
        CHECK(status_ok(s), "%s: fmi2SetupExperiment returned %d", fmu->id, (int)s);
        ok &= status_ok(s);
        for (int k = 0; k < run->scenario->nsets; k++) {
            const Var *var = find_var(fmu, run->scenario->set_name[k]);
            if (!var) continue;
            double value = run->scenario->set_value[k];
            if (var->type == 'R') s = fmu->api.SetReal(run->c[i], &var->vr, 1, &value);
            else if (var->type == 'I') {
                fmi2Integer integer = (fmi2Integer)value;
                s = fmu->api.SetInteger(run->c[i], &var->vr, 1, &integer);
            } else {
                fmi2Boolean boolean = value != 0.0;
                s = fmu->api.SetBoolean(run->c[i], &var->vr, 1, &boolean);
            }
            CHECK(status_ok(s), "%s: setting %s returned %d", fmu->id, var->name, (int)s);
            ok &= status_ok(s);
        }
        s = fmu->api.EnterInitializationMode(run->c[i]);
        CHECK(status_ok(s), "%s: fmi2EnterInitializationMode returned %d", fmu->id, (int)s);
        s = fmu->api.ExitInitializationMode(run->c[i]);
        CHECK(status_ok(s), "%s: fmi2ExitInitializationMode returned %d", fmu->id, (int)s);
        ok &= status_ok(s) && get_outputs(run, i);
    }
    run->time = 0.0;
    run->steps = 0;
    return ok;
}

/* One communication step of every FMU, Gauss-Seidel in plan order. */
static int step_run(Run *run) {
    for (int i = 0; i < nfmus; i++) {
        const Fmu *fmu = &fmus[i];
        for (int k = 0; k < fmu->ninputs; k++) {
            int j = run->feed_fmu[i][k];
            if (j < 0) continue;
            double value = run->outputs[j][run->feed_output[i][k]];
            fmi2Status s = fmu->api.SetReal(run->c[i], &fmu->vars[fmu->inputs[k]].vr, 1, &value);
            if (!status_ok(s)) {
                CHECK(0, "%s: setting input %s returned %d", fmu->id,
                      fmu->vars[fmu->inputs[k]].name, (int)s);
                return 0;
            }
        }
        fmi2Status s = fmu->api.DoStep(run->c[i], run->time, run->h, 1);
        if (!status_ok(s)) {
            CHECK(0, "%s %s: fmi2DoStep(%.9g, %g) returned %d", fmu->id, run->scenario->name,
                  run->time, run->h, (int)s);
            return 0;
        }
        if (!get_outputs(run, i)) return 0;
    }
    run->time += run->h;
    run->steps++;
    return 1;
}

static long total_outputs(void) {
    long n = 0;
    for (int i = 0; i < nfmus; i++) n += fmus[i].noutputs;
    return n;
}

static void flatten(const Run *run, double *row) {
    long n = 0;
    for (int i = 0; i < nfmus; i++)
        for (int m = 0; m < fmus[i].noutputs; m++) row[n++] = run->outputs[i][m];
}

static void write_row(FILE *out, const Run *run) {
    fprintf(out, "%s %ld %016" PRIx64, run->scenario->name, run->steps, bits_of(run->time));
    for (int i = 0; i < nfmus; i++)
        for (int m = 0; m < fmus[i].noutputs; m++)
            fprintf(out, " %016" PRIx64, bits_of(run->outputs[i][m]));
    fputc('\n', out);
}

static int rows_equal(const double *a, const double *b, long n) {
    return memcmp(a, b, (size_t)n * sizeof(double)) == 0;
}

/* FMU states at step `steps`: a restored state and a serialized-and-restored state must
 * repeat the next `count` steps bit for bit (FMI 2.0 §2.1.8). */
static void check_states(Run *run, int count) {
    const long width = total_outputs();
    double *first = calloc((size_t)(count * width), sizeof(double));
    double *again = calloc((size_t)width, sizeof(double));
    fmi2FMUstate saved[MAX_FMUS] = {0};
    double saved_outputs[MAX_FMUS][MAX_VARS];
    const double saved_time = run->time;
    const long saved_steps = run->steps;
    memcpy(saved_outputs, run->outputs, sizeof saved_outputs);
    for (int i = 0; i < nfmus; i++) {
        fmi2Status s = fmus[i].api.GetFMUstate(run->c[i], &saved[i]);
        CHECK(status_ok(s) && saved[i], "%s: fmi2GetFMUstate returned %d", fmus[i].id, (int)s);
    }
    for (int k = 0; k < count && step_run(run); k++) flatten(run, first + k * width);

    for (int round = 0; round < 3; round++) {
        /* round 0: fmi2SetFMUstate of the saved state; round 1: of its serialized copy;
           round 2: the saved state again, from which the caller goes on (so that its record
           holds every step once). */
        for (int i = 0; i < nfmus; i++) {
            fmi2FMUstate state = saved[i];
            fmi2FMUstate copy = NULL;
            if (round == 1) {
                size_t size = 0;
                fmi2Status s = fmus[i].api.SerializedFMUstateSize(run->c[i], saved[i], &size);
                CHECK(status_ok(s) && size > 0, "%s: fmi2SerializedFMUstateSize: %d, %zu bytes",
                      fmus[i].id, (int)s, size);
                fmi2Byte *bytes = malloc(size ? size : 1);
                s = fmus[i].api.SerializeFMUstate(run->c[i], saved[i], bytes, size);
                CHECK(status_ok(s), "%s: fmi2SerializeFMUstate returned %d", fmus[i].id, (int)s);
                s = fmus[i].api.DeSerializeFMUstate(run->c[i], bytes, size, &copy);
                CHECK(status_ok(s) && copy, "%s: fmi2DeSerializeFMUstate returned %d",
                      fmus[i].id, (int)s);
                free(bytes);
                state = copy;
            }
            fmi2Status s = fmus[i].api.SetFMUstate(run->c[i], state);
            CHECK(status_ok(s), "%s: fmi2SetFMUstate (%s) returned %d", fmus[i].id,
                  round ? "deserialized" : "saved", (int)s);
            if (copy) {
                s = fmus[i].api.FreeFMUstate(run->c[i], &copy);
                CHECK(status_ok(s) && !copy, "%s: fmi2FreeFMUstate returned %d", fmus[i].id,
                      (int)s);
            }
        }
        memcpy(run->outputs, saved_outputs, sizeof saved_outputs);
        run->time = saved_time;
        run->steps = saved_steps;
        if (round == 2) break;
        for (int k = 0; k < count && step_run(run); k++) {
            flatten(run, again);
            CHECK(rows_equal(first + k * width, again, width),
                  "%s: step %d after fmi2SetFMUstate (%s) differs from the first run",
                  run->scenario->name, k, round ? "deserialized" : "saved");
        }
    }
    for (int i = 0; i < nfmus; i++) {
        fmi2Status s = fmus[i].api.FreeFMUstate(run->c[i], &saved[i]);
        CHECK(status_ok(s), "%s: fmi2FreeFMUstate returned %d", fmus[i].id, (int)s);
    }
    free(first);
    free(again);
}

static int lifecycle(const char *out_path, double h) {
    if (nscenarios < 1) {
        fprintf(stderr, "the plan has no scenario\n");
        return 2;
    }
    FILE *out = fopen(out_path, "wb"); /* "b": no CR before LF on Windows */
    if (!out) {
        fprintf(stderr, "cannot write %s\n", out_path);
        return 2;
    }
    fprintf(out, "# scenario step time");
    for (int i = 0; i < nfmus; i++)
        for (int m = 0; m < fmus[i].noutputs; m++)
            fprintf(out, " %s.%s", fmus[i].id, fmus[i].vars[fmus[i].outputs[m]].name);
    fputc('\n', out);

    /* Every scenario at once: one instance of each FMU per scenario, stepped in turn. */
    static Run runs[MAX_SCENARIOS];
    const long width = total_outputs();
    enum { REPEAT = 50, STATE_STEPS = 40 };
    double *head[MAX_SCENARIOS], *peak[MAX_SCENARIOS];
    long total[MAX_SCENARIOS];
    for (int r = 0; r < nscenarios; r++) {
        memset(&runs[r], 0, sizeof runs[r]);
        runs[r].scenario = &scenarios[r];
        runs[r].h = h;
        connect_by_name(&runs[r]);
        head[r] = calloc((size_t)(REPEAT * width), sizeof(double));
        peak[r] = calloc((size_t)width, sizeof(double));
        /* The same number of steps on both platforms, without a step past the stop time. */
        total[r] = (long)floor(scenarios[r].stop / h * (1.0 - 1e-12));
        if (!start_run(&runs[r], 1)) return 1;
    }
    int running = 1;
    double *row = calloc((size_t)width, sizeof(double));
    for (long k = 0; running; k++) {
        running = 0;
        for (int r = 0; r < nscenarios; r++) {
            Run *run = &runs[r];
            if (run->steps >= total[r]) continue;
            running = 1;
            if (run->steps == total[r] / 2) check_states(run, STATE_STEPS);
            if (!step_run(run)) return 1;
            flatten(run, row);
            if (run->steps <= REPEAT) memcpy(head[r] + (run->steps - 1) * width, row,
                                             (size_t)width * sizeof(double));
            for (long m = 0; m < width; m++)
                if (fabs(row[m]) > fabs(peak[r][m])) peak[r][m] = row[m];
            write_row(out, run);
        }
    }
    fclose(out);

    /* Status queries, terminate, reset and a second start that repeats the first steps. */
    for (int r = 0; r < nscenarios; r++) {
        Run *run = &runs[r];
        for (int i = 0; i < nfmus; i++) {
            const Api *api = &fmus[i].api;
            fmi2Boolean terminated = 1;
            fmi2Real last = -1.0;
            CHECK(api->GetBooleanStatus(run->c[i], fmi2Terminated, &terminated) == fmi2OK &&
                      !terminated,
                  "%s: fmi2GetBooleanStatus(fmi2Terminated)", fmus[i].id);
            CHECK(api->GetRealStatus(run->c[i], fmi2LastSuccessfulTime, &last) == fmi2OK &&
                      fabs(last - run->time) <= 1e-9 * fmax(1.0, run->time),
                  "%s: fmi2LastSuccessfulTime %.17g, expected %.17g", fmus[i].id, last,
                  run->time);
            CHECK(api->Terminate(run->c[i]) == fmi2OK, "%s: fmi2Terminate", fmus[i].id);
            CHECK(api->Reset(run->c[i]) == fmi2OK, "%s: fmi2Reset", fmus[i].id);
        }
        if (!start_run(run, 1)) return 1;
        for (long k = 0; k < REPEAT && step_run(run); k++) {
            flatten(run, row);
            CHECK(rows_equal(head[r] + k * width, row, width),
                  "%s: step %ld after fmi2Reset differs from the first run", scenarios[r].name,
                  k + 1);
        }
        for (int i = 0; i < nfmus; i++) {
            CHECK(fmus[i].api.Terminate(run->c[i]) == fmi2OK, "%s: fmi2Terminate", fmus[i].id);
            fmus[i].api.FreeInstance(run->c[i]);
            run->c[i] = NULL;
            CHECK(run->log[i].warnings == 0 && run->log[i].errors == 0,
                  "%s %s: %d warning(s) and %d error(s) logged, last: %s", fmus[i].id,
                  scenarios[r].name, run->log[i].warnings, run->log[i].errors,
                  run->log[i].last);
        }
        long m = 0;
        for (int i = 0; i < nfmus; i++)
            for (int o = 0; o < fmus[i].noutputs; o++, m++)
                if (strstr(fmus[i].vars[fmus[i].outputs[o]].name, "contactForce"))
                    printf("%s %s: %s peak %.1f N (%ld steps of %g s)\n", PLATFORM,
                           scenarios[r].name, fmus[i].vars[fmus[i].outputs[o]].name,
                           peak[r][m], total[r], h);
        free(head[r]);
        free(peak[r]);
    }
    free(row);
    return failures ? 1 : 0;
}

/* ---- robustness ----------------------------------------------------------------------- */
static uint64_t rng_state = 0x9E3779B97F4A7C15u;
static uint64_t next_random(void) { /* xorshift64*: the same sequence on every platform */
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return rng_state * 2685821657736338717u;
}

static uint64_t fnv1a64(const unsigned char *bytes, size_t n) {
    uint64_t hash = 0xcbf29ce484222325u;
    for (size_t i = 0; i < n; i++) hash = (hash ^ bytes[i]) * 0x100000001b3u;
    return hash;
}

/* An instance that has passed initialization and `steps` steps of the FMU's defaults. */
static fmi2Component ready(const Fmu *fmu, Log *log, int steps, double h) {
    fmi2Component c = instantiate(fmu, "robust", log);
    if (!c) return NULL;
    if (fmu->api.SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) != fmi2OK ||
        fmu->api.EnterInitializationMode(c) != fmi2OK ||
        fmu->api.ExitInitializationMode(c) != fmi2OK) {
        fmu->api.FreeInstance(c);
        return NULL;
    }
    for (int k = 0; k < steps; k++)
        if (fmu->api.DoStep(c, k * h, h, 1) != fmi2OK) {
            fmu->api.FreeInstance(c);
            return NULL;
        }
    return c;
}

static void robust_fmu(const Fmu *fmu, const Fmu *other) {
    const Api *api = &fmu->api;
    const double h = 78e-6;
    Log log;
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, &log};
    printf("%s %s: robustness\n", PLATFORM, fmu->id);

    CHECK(!strcmp(api->GetTypesPlatform(), "default"), "%s: fmi2GetTypesPlatform", fmu->id);
    CHECK(!strcmp(api->GetVersion(), "2.0"), "%s: fmi2GetVersion", fmu->id);

    /* fmi2Instantiate refusals (FMI 2.0 §2.1.5): NULL, an error message, no crash. */
    struct { const char *what, *name; int type; const char *guid; } refused[] = {
        {"NULL instance name", NULL, fmi2CoSimulation, fmu->guid},
        {"empty instance name", "", fmi2CoSimulation, fmu->guid},
        {"model exchange", "x", fmi2ModelExchange, fmu->guid},
        {"fmuType 7", "x", 7, fmu->guid},
        {"NULL GUID", "x", fmi2CoSimulation, NULL},
        {"wrong GUID", "x", fmi2CoSimulation, "{00000000-%s%n%s%n-%d}"},
    };
    for (size_t k = 0; k < sizeof refused / sizeof refused[0]; k++) {
        memset(&log, 0, sizeof log);
        fmi2Component c = api->Instantiate(refused[k].name, (fmi2Type)refused[k].type,
                                           refused[k].guid, fmu->uri, &callbacks, 0, 0);
        CHECK(c == NULL && log.errors == 1, "%s: fmi2Instantiate with %s gave %p, %d error(s)",
              fmu->id, refused[k].what, c, log.errors);
        if (c) api->FreeInstance(c);
    }
    /* printf directives in the host's text come back literally: the FMU passes them as the
       argument of "%s" through the variadic call on this ABI, never as the format. */
    CHECK(strstr(log.last, "{00000000-%s%n%s%n-%d}") != NULL,
          "%s: the wrong GUID did not come back literally in the message: %s", fmu->id, log.last);
    CHECK(api->Instantiate("x", fmi2CoSimulation, fmu->guid, fmu->uri, NULL, 0, 0) == NULL,
          "%s: fmi2Instantiate with NULL callbacks", fmu->id);

    /* fmuResourceLocation: NULL is fine; a location this platform cannot open is a warning. */
    struct { const char *uri; int warns; } locations[] = {
        {NULL, 0},
        {"http://example.org/resources", 1},
        {"file:relative/resources", 1},
        {"file:///bad%zz/resources", 1},
#ifdef _WIN32
        {"file:///C:/Program%20Files/My%20Tool/resources", 0},
        {"file:/C:/Program Files/resources", 0},
        {"file://localhost/C:/x/resources", 0},
        {"file://fileserver/share/FMUs/resources", 0}, /* a UNC path: handled */
        {"file://fileserver", 1},                      /* a host without a share */
#else
        {"file:///tmp/My%20Tool/resources", 0},
        {"file://localhost/tmp/resources", 0},
        {"file://fileserver/share/FMUs/resources", 1}, /* a remote host: refused */
#endif
    };
    for (size_t k = 0; k < sizeof locations / sizeof locations[0]; k++) {
        memset(&log, 0, sizeof log);
        fmi2Component c = api->Instantiate("uri", fmi2CoSimulation, fmu->guid, locations[k].uri,
                                           &callbacks, 0, 1);
        CHECK(c != NULL && log.warnings == locations[k].warns && log.errors == 0,
              "%s: fmuResourceLocation %s: %s, %d warning(s) (expected %d), last: %s", fmu->id,
              locations[k].uri ? locations[k].uri : "NULL", c ? "instance" : "NULL",
              log.warnings, locations[k].warns, log.last);
        api->FreeInstance(c);
    }

    /* No logger at all: the FMU must not call through NULL. */
    fmi2CallbackFunctions silent = {NULL, NULL, NULL, NULL, NULL};
    fmi2Component quiet = api->Instantiate("quiet", fmi2CoSimulation, fmu->guid, fmu->uri,
                                           &silent, 0, 1);
    CHECK(quiet != NULL, "%s: fmi2Instantiate without a logger", fmu->id);
    if (quiet) {
        CHECK(api->DoStep(quiet, 0.0, h, 1) == fmi2Error, "%s: unlogged wrong-state call",
              fmu->id);
        CHECK(api->SetupExperiment(quiet, 0, 0.0, 0.0, 0, 0.0) == fmi2OK &&
                  api->EnterInitializationMode(quiet) == fmi2OK &&
                  api->ExitInitializationMode(quiet) == fmi2OK &&
                  api->DoStep(quiet, 0.0, h, 1) == fmi2OK,
              "%s: life cycle without a logger", fmu->id);
        api->FreeInstance(quiet);
    }

    /* NULL instances: an error, never a crash; fmi2FreeInstance(NULL) is a no-op. */
    fmi2ValueReference vr0 = fmu->vars[0].vr;
    double real = 0.0;
    fmi2FMUstate state = NULL;
    size_t size = 0;
    fmi2Status status;
    api->FreeInstance(NULL);
    CHECK(api->SetupExperiment(NULL, 0, 0, 0, 0, 0) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->EnterInitializationMode(NULL) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->ExitInitializationMode(NULL) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->DoStep(NULL, 0.0, h, 1) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->GetReal(NULL, &vr0, 1, &real) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->SetReal(NULL, &vr0, 1, &real) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->GetFMUstate(NULL, &state) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->SerializedFMUstateSize(NULL, state, &size) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->GetStatus(NULL, fmi2DoStepStatus, &status) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->Terminate(NULL) == fmi2Error, "%s: NULL c", fmu->id);
    CHECK(api->Reset(NULL) == fmi2Error, "%s: NULL c", fmu->id);

    /* Calls in the wrong state (FMI 2.0 §4.2.4), each on a fresh instance. */
    enum { WRONG_STATE_CASES = 6 };
    for (int k = 0; k < WRONG_STATE_CASES; k++) {
        memset(&log, 0, sizeof log);
        fmi2Component c = instantiate(fmu, "state", &log);
        if (!c) {
            CHECK(0, "%s: fmi2Instantiate", fmu->id);
            continue;
        }
        fmi2Status got = fmi2OK;
        const char *what = "";
        switch (k) {
        case 0: what = "fmi2DoStep before initialization"; got = api->DoStep(c, 0.0, h, 1); break;
        case 1: what = "fmi2ExitInitializationMode before Enter";
            got = api->ExitInitializationMode(c); break;
        case 2: what = "fmi2Terminate while instantiated"; got = api->Terminate(c); break;
        case 3: what = "fmi2SetupExperiment in initialization mode";
            api->EnterInitializationMode(c);
            got = api->SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0); break;
        case 4: what = "fmi2EnterInitializationMode twice";
            api->EnterInitializationMode(c);
            got = api->EnterInitializationMode(c); break;
        case 5: what = "fmi2DoStep after fmi2Terminate";
            api->EnterInitializationMode(c);
            api->ExitInitializationMode(c);
            api->Terminate(c);
            got = api->DoStep(c, 0.0, h, 1); break;
        }
        CHECK(got == fmi2Error && log.errors >= 1, "%s: %s returned %d with %d error(s) logged",
              fmu->id, what, (int)got, log.errors);
        api->FreeInstance(c);
    }

    /* Bad arguments on an initialized instance, each on a fresh one. */
    enum { ARGUMENT_CASES = 9 };
    for (int k = 0; k < ARGUMENT_CASES; k++) {
        memset(&log, 0, sizeof log);
        fmi2Component c = ready(fmu, &log, 1, h);
        if (!c) {
            CHECK(0, "%s: no initialized instance", fmu->id);
            continue;
        }
        fmi2ValueReference unknown = 999999;
        fmi2Status got = fmi2OK;
        const char *what = "";
        switch (k) {
        case 0: what = "fmi2GetReal with vr NULL"; got = api->GetReal(c, NULL, 1, &real); break;
        case 1: what = "fmi2GetReal with value NULL"; got = api->GetReal(c, &vr0, 1, NULL); break;
        case 2: what = "fmi2GetReal of an unknown vr"; got = api->GetReal(c, &unknown, 1, &real);
            break;
        case 3: what = "fmi2DoStep with h = 0"; got = api->DoStep(c, h, 0.0, 1); break;
        case 4: what = "fmi2DoStep with h < 0"; got = api->DoStep(c, h, -h, 1); break;
        case 5: what = "fmi2DoStep with h = NaN"; got = api->DoStep(c, h, nan(""), 1); break;
        case 6: what = "fmi2DoStep at another time"; got = api->DoStep(c, 1.0, h, 1); break;
        case 7: what = "fmi2GetFMUstate into NULL"; got = api->GetFMUstate(c, NULL); break;
        case 8: what = "fmi2DeSerializeFMUstate of NULL";
            got = api->DeSerializeFMUstate(c, NULL, 16, &state); break;
        }
        CHECK(got == fmi2Error && log.errors >= 1, "%s: %s returned %d with %d error(s) logged",
              fmu->id, what, (int)got, log.errors);
        CHECK(api->DoStep(c, h, h, 1) == fmi2OK, "%s: the instance goes on after %s", fmu->id,
              what);
        api->FreeInstance(c);
    }

    /* Fuzzed serialized states: flipped bytes, truncations and garbage are refused (the
       format carries a checksum); flips with the checksum made good again reach the field
       checks, and whatever they let through must still step or be refused, never crash. */
    memset(&log, 0, sizeof log);
    fmi2Component c = ready(fmu, &log, 20, h);
    CHECK(c != NULL, "%s: no initialized instance for the fuzzing", fmu->id);
    if (!c) return;
    fmi2FMUstate good = NULL;
    CHECK(api->GetFMUstate(c, &good) == fmi2OK, "%s: fmi2GetFMUstate", fmu->id);
    CHECK(api->SerializedFMUstateSize(c, good, &size) == fmi2OK && size > 16,
          "%s: fmi2SerializedFMUstateSize", fmu->id);
    unsigned char *bytes = malloc(size), *fuzzed = malloc(size + 1);
    CHECK(api->SerializeFMUstate(c, good, (fmi2Byte *)bytes, size) == fmi2OK,
          "%s: fmi2SerializeFMUstate", fmu->id);
    CHECK(api->SerializeFMUstate(c, good, (fmi2Byte *)bytes, size - 1) == fmi2Error,
          "%s: fmi2SerializeFMUstate into a buffer one byte short", fmu->id);
    enum { FUZZ_CASES = 400 };
    int refused_raw = 0, refused_resealed = 0, accepted_resealed = 0, resealed = 0;
    for (int k = 0; k < FUZZ_CASES; k++) {
        size_t n = size;
        memcpy(fuzzed, bytes, size);
        int reseal = k % 2;
        switch ((k / 2) % 4) {
        case 0: { /* one to four flipped bits anywhere */
            int flips = 1 + (int)(next_random() % 4);
            for (int f = 0; f < flips; f++)
                fuzzed[next_random() % size] ^= (unsigned char)(1u << (next_random() % 8));
            break;
        }
        case 1: /* a truncation */
            n = (size_t)(next_random() % size);
            break;
        case 2: /* one byte more */
            fuzzed[size] = (unsigned char)next_random();
            n = size + 1;
            break;
        case 3: /* garbage after the magic and version */
            for (size_t b = 12; b < size; b++) fuzzed[b] = (unsigned char)next_random();
            break;
        }
        if (reseal && n >= 8) {
            uint64_t hash = fnv1a64(fuzzed, n - 8);
            for (int b = 0; b < 8; b++) fuzzed[n - 8 + b] = (unsigned char)(hash >> (8 * b));
        }
        int identical = n == size && memcmp(fuzzed, bytes, size) == 0;
        fmi2FMUstate copy = NULL;
        fmi2Status got = api->DeSerializeFMUstate(c, (const fmi2Byte *)fuzzed, n, &copy);
        if (identical) continue;
        if (!reseal) {
            CHECK(got == fmi2Error && copy == NULL,
                  "%s: fuzz case %d (%zu bytes, checksum not resealed) returned %d", fmu->id, k,
                  n, (int)got);
            refused_raw += got == fmi2Error;
        } else {
            resealed++;
            if (got == fmi2OK) {
                accepted_resealed++;
                /* Let through by every field check: it must be usable or refused. */
                fmi2Status set = api->SetFMUstate(c, copy);
                if (set == fmi2OK) {
                    double t = -1.0;
                    api->GetRealStatus(c, fmi2LastSuccessfulTime, &t);
                    api->DoStep(c, t, h, 1);
                    api->GetReal(c, &vr0, 1, &real);
                }
                api->FreeFMUstate(c, &copy);
                /* back to the good state for the next case */
                CHECK(api->SetFMUstate(c, good) == fmi2OK, "%s: fmi2SetFMUstate after case %d",
                      fmu->id, k);
            } else {
                CHECK(got == fmi2Error && copy == NULL, "%s: fuzz case %d returned %d", fmu->id,
                      k, (int)got);
                refused_resealed++;
            }
        }
    }
    /* A state of another model of this binary is refused. */
    if (other) {
        Log other_log;
        memset(&other_log, 0, sizeof other_log);
        fmi2Component d = ready(other, &other_log, 1, h);
        fmi2FMUstate foreign = NULL;
        size_t foreign_size = 0;
        if (d && other->api.GetFMUstate(d, &foreign) == fmi2OK &&
            other->api.SerializedFMUstateSize(d, foreign, &foreign_size) == fmi2OK) {
            fmi2Byte *foreign_bytes = malloc(foreign_size);
            other->api.SerializeFMUstate(d, foreign, foreign_bytes, foreign_size);
            fmi2FMUstate copy = NULL;
            CHECK(api->DeSerializeFMUstate(c, foreign_bytes, foreign_size, &copy) == fmi2Error,
                  "%s: a serialized state of %s was accepted", fmu->id, other->id);
            free(foreign_bytes);
            other->api.FreeFMUstate(d, &foreign);
        } else {
            CHECK(0, "%s: no state of %s", fmu->id, other->id);
        }
        other->api.FreeInstance(d);
    }
    double t = -1.0;
    CHECK(api->GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK &&
              api->DoStep(c, t, h, 1) == fmi2OK,
          "%s: the instance steps on after the fuzzing", fmu->id);
    api->FreeFMUstate(c, &good);
    api->FreeInstance(c);
    free(bytes);
    free(fuzzed);
    printf("%s %s: %d raw fuzzed states refused; %d with the checksum resealed: %d refused, "
           "%d accepted and survived\n",
           PLATFORM, fmu->id, refused_raw, resealed, refused_resealed, accepted_resealed);
}

/* ---- the C library's transcendental functions ------------------------------------------ */
/* sin, cos, tan, exp and pow of the same arguments (in the model's ranges), as raw bits, so
 * that the two platforms' C libraries can be compared: the FMU binary calls the same ones. */
static int libm(const char *out_path) {
    FILE *out = fopen(out_path, "wb");
    if (!out) return 2;
    for (int k = 0; k < 100000; k++) {
        volatile double x = 20.0 * ((double)(next_random() >> 11) / 9007199254740992.0) - 10.0;
        volatile double y = 3.0 * ((double)(next_random() >> 11) / 9007199254740992.0);
        double results[5] = {sin(x), cos(x), tan(x), exp(x), pow(y, 1.5)};
        fwrite(results, sizeof results[0], 5, out);
    }
    fclose(out);
    return 0;
}

/* ---- benchmark ------------------------------------------------------------------------ */
static int bench(int rounds, double h) {
    static Run run;
    long steps = (long)floor(scenarios[0].stop / h * (1.0 - 1e-12));
    for (int round = 0; round < rounds; round++) {
        memset(&run, 0, sizeof run);
        run.scenario = &scenarios[0];
        run.h = h;
        connect_by_name(&run);
        double start = wall_seconds();
        if (!start_run(&run, round)) return 1;
        while (run.steps < steps)
            if (!step_run(&run)) return 1;
        double wall = wall_seconds() - start;
        printf("%s %s round %d: %.4f s wall for %ld steps of %g s (%.2f us per step)\n",
               PLATFORM, scenarios[0].name, round, wall, steps, h, 1e6 * wall / steps);
        for (int i = 0; i < nfmus; i++) {
            fmus[i].api.Terminate(run.c[i]);
            fmus[i].api.FreeInstance(run.c[i]);
        }
    }
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s lifecycle PLAN OUT [h] | robust PLAN | bench PLAN ROUNDS [h] "
                        "| libm OUT\n",
                argv[0]);
        return 2;
    }
    verbose = getenv("DRIVER_VERBOSE") != NULL;
    if (!strcmp(argv[1], "libm")) return libm(argv[2]);
    if (!read_plan(argv[2])) return 2;
    if (!strcmp(argv[1], "lifecycle") && argc >= 4)
        return lifecycle(argv[3], argc > 4 ? strtod(argv[4], NULL) : 78e-6);
    if (!strcmp(argv[1], "robust")) {
        for (int i = 0; i < nfmus; i++)
            robust_fmu(&fmus[i], nfmus > 1 ? &fmus[(i + 1) % nfmus] : NULL);
        printf("%s robustness: %d failure(s)\n", PLATFORM, failures);
        return failures ? 1 : 0;
    }
    if (!strcmp(argv[1], "bench") && argc >= 4 && nscenarios > 0)
        return bench(atoi(argv[3]), argc > 4 ? strtod(argv[4], NULL) : 78e-6);
    fprintf(stderr, "unknown command %s\n", argv[1]);
    return 2;
}
