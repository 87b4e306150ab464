/* Robustness of every FMU of the plan through its C interface: refused arguments (NULL
 * pointers, unknown value references), calls in the wrong state, and fuzzed serialized
 * states, each of which must be refused with a logged error and change nothing. */
#include "driver.h"
/* ---- robustness ----------------------------------------------------------------------- */
static uint64_t rng_state = 0x9E3779B97F4A7C15u;
uint64_t next_random(void) { /* xorshift64*: the same sequence on every platform */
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

void robust_fmu(const Fmu *fmu, const Fmu *other) {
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

    /* fmuResourceLocation: NULL is fine; a location this platform cannot open is a warning.
     * An FMU the binary builds from its resources (a consist file's) is refused, with one
     * error, wherever the location does not hold them. */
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
        int expected_errors = fmu->from_resources ? 1 : 0;
        CHECK((c != NULL) == !fmu->from_resources && log.warnings == locations[k].warns &&
                  log.errors == expected_errors,
              "%s: fmuResourceLocation %s: %s, %d warning(s) (expected %d), %d error(s) "
              "(expected %d), last: %s",
              fmu->id, locations[k].uri ? locations[k].uri : "NULL", c ? "instance" : "NULL",
              log.warnings, locations[k].warns, log.errors, expected_errors, log.last);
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

