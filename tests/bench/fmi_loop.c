/* The cost of a Co-Simulation step through the FMI 2.0 C interface, as a host
 * written in C pays it: each communication step sets the inputs, calls
 * fmi2DoStep and reads every output, the loop of any master that couples the
 * FMU at audio rate (issue 9: "flow and FMI overhead included").
 *
 *   fmi_loop BINARY GUID RESOURCE_URI STEP WARMUP_S TIMED_S INPUT_VR OUTPUT_VRS [T:VR=VALUE ...]
 *
 * BINARY the FMU's shared library, GUID its modelDescription.xml guid,
 * OUTPUT_VRS a comma-separated list of the output value references, and each
 * T:VR=VALUE a start value (T = r Real, i Integer, b Boolean) set before
 * initialization. Prints one JSON object: microseconds per communication step.
 * Built and run by tests/python/bench_fmi.py.
 */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef int fmi2Status;

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", name ? name : "", status, category ? category : "");
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void *symbol(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "fmi_loop: %s not exported\n", name);
        exit(2);
    }
    return f;
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void check(fmi2Status s, const char *what) {
    if (s > 1) { /* fmi2OK = 0, fmi2Warning = 1 */
        fprintf(stderr, "fmi_loop: %s returned status %d\n", what, s);
        exit(3);
    }
}

int main(int argc, char **argv) {
    if (argc < 9) {
        fprintf(stderr, "usage: fmi_loop BINARY GUID RESOURCE_URI STEP WARMUP_S TIMED_S "
                        "INPUT_VR OUTPUT_VRS [T:VR=VALUE ...]\n");
        return 1;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "fmi_loop: %s\n", dlerror());
        return 2;
    }
    fmi2Component (*instantiate)(const char *, int, const char *, const char *,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean) =
        symbol(lib, "fmi2Instantiate");
    fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) =
        symbol(lib, "fmi2SetupExperiment");
    fmi2Status (*enter_init)(fmi2Component) = symbol(lib, "fmi2EnterInitializationMode");
    fmi2Status (*exit_init)(fmi2Component) = symbol(lib, "fmi2ExitInitializationMode");
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *) =
        symbol(lib, "fmi2SetReal");
    fmi2Status (*set_integer)(fmi2Component, const fmi2ValueReference *, size_t,
                              const fmi2Integer *) = symbol(lib, "fmi2SetInteger");
    fmi2Status (*set_boolean)(fmi2Component, const fmi2ValueReference *, size_t,
                              const fmi2Boolean *) = symbol(lib, "fmi2SetBoolean");
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *) =
        symbol(lib, "fmi2GetReal");
    fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) =
        symbol(lib, "fmi2DoStep");
    fmi2Status (*terminate)(fmi2Component) = symbol(lib, "fmi2Terminate");
    void (*free_instance)(fmi2Component) = symbol(lib, "fmi2FreeInstance");

    const double h = atof(argv[4]), warmup = atof(argv[5]), timed = atof(argv[6]);
    const fmi2ValueReference input = (fmi2ValueReference)strtoul(argv[7], NULL, 10);
    fmi2ValueReference outputs[256];
    size_t n_out = 0;
    for (char *tok = strtok(argv[8], ","); tok && n_out < 256; tok = strtok(NULL, ","))
        outputs[n_out++] = (fmi2ValueReference)strtoul(tok, NULL, 10);

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("bench", 1 /* fmi2CoSimulation */, argv[2], argv[3],
                                  &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi_loop: fmi2Instantiate failed\n");
        return 3;
    }
    check(setup(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
    for (int k = 9; k < argc; k++) {
        char type;
        unsigned vr;
        char value[64];
        if (sscanf(argv[k], "%c:%u=%63s", &type, &vr, value) != 3) {
            fprintf(stderr, "fmi_loop: bad start value %s\n", argv[k]);
            return 1;
        }
        fmi2ValueReference r = vr;
        if (type == 'r') {
            fmi2Real v = atof(value);
            check(set_real(c, &r, 1, &v), "fmi2SetReal");
        } else if (type == 'i') {
            fmi2Integer v = atoi(value);
            check(set_integer(c, &r, 1, &v), "fmi2SetInteger");
        } else {
            fmi2Boolean v = strcmp(value, "true") == 0 || strcmp(value, "1") == 0;
            check(set_boolean(c, &r, 1, &v), "fmi2SetBoolean");
        }
    }
    check(enter_init(c), "fmi2EnterInitializationMode");
    check(exit_init(c), "fmi2ExitInitializationMode");

    double values[256], t = 0.0, p_sub = 0.0, sink = 0.0;
    check(get_real(c, &input, 1, &p_sub), "fmi2GetReal");
    const long n_warm = (long)(warmup / h + 0.5), n_timed = (long)(timed / h + 0.5);
    double t0 = 0.0;
    for (long k = 0; k < n_warm + n_timed; k++) {
        if (k == n_warm)
            t0 = now();
        check(set_real(c, &input, 1, &p_sub), "fmi2SetReal");
        check(do_step(c, t, h, 1), "fmi2DoStep");
        check(get_real(c, outputs, n_out, values), "fmi2GetReal");
        sink += values[0];
        t += h;
    }
    const double per_step = (now() - t0) / (double)n_timed;
    printf("{\"us_per_step\": %.4f, \"steps_timed\": %ld, \"outputs_read\": %zu, "
           "\"real_time_factor_44k1\": %.4f, \"checksum\": %.17g}\n",
           per_step * 1e6, n_timed, n_out, (1.0 / 44100.0) / per_step, sink);
    terminate(c);
    free_instance(c);
    return 0;
}
