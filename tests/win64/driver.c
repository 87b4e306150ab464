/* A small FMI 2.0 co-simulation master in portable C (driver.c, robustness.c, driver.h),
 * built twice: with mingw-w64 for win64 (run under Wine on binaries/win64/<id>.dll) and with
 * the host's gcc for linux64 (on binaries/linux64/<id>.so), so that the two binaries of every FMU are driven by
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
#include "driver.h"

Fmu fmus[MAX_FMUS];
int nfmus;
Scenario scenarios[MAX_SCENARIOS];
int nscenarios;
int failures;
int verbose;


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
        if (!strcmp(f[0], "fmu") && n >= 5 && nfmus < MAX_FMUS) {
            Fmu *fmu = &fmus[nfmus++];
            copy_text(fmu->id, sizeof fmu->id, f[1]);
            copy_text(fmu->guid, sizeof fmu->guid, f[2]);
            copy_text(fmu->binary, sizeof fmu->binary, f[3]);
            copy_text(fmu->uri, sizeof fmu->uri, f[4]);
            fmu->from_resources = n == 6 && !strcmp(f[5], "resources");
        } else if (!strcmp(f[0], "var") && n == 5 && nfmus > 0) {
            Fmu *fmu = &fmus[nfmus - 1];
            if (fmu->nvars == MAX_VARS) {
                /* A plan the driver cannot hold is a failure, never a silent partial check. */
                fprintf(stderr, "FAILED: %s declares more than %d variables\n", fmu->id, MAX_VARS);
                exit(1);
            }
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


void logger(void *environment, const char *instance, fmi2Status status,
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

fmi2Component instantiate(const Fmu *fmu, const char *name, Log *log) {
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
