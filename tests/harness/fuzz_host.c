/*
 * Reliability harness for the railfmu FMUs: a plain C host that dlopens an FMU's
 * binary and drives it the way a careless or hostile importer could (issue 15).
 *
 *   fuzz_host fuzz    SO VARS GUID RESOURCES [-n N] [-s SEED] [-j JOBS] [-l OPS] [-m MiB] [-t SEC] [-P %] [-i EXITS] [-v]
 *       N random call sequences of OPS calls (default 40), each in its own forked child
 *       under an address-space limit (setrlimit RLIMIT_AS, -m MiB, default 2048) and an
 *       alarm (-t s, default 10): signals, hangs and status codes are counted; a crash,
 *       hang or abort exits 1. A sequence past the alarm runs once more, alone, and is a
 *       hang only if it is past it again (a loaded machine starves children). P % of the sequences (default 80) start from an instance
 *       the parent initialised before forking; a sequence makes at most EXITS calls of
 *       fmi2ExitInitializationMode (the slow one). Sequence i has the seed SEED*1000003+i:
 *       "-n 1 -s ..." does not reproduce it, the seed is printed with every failure
 *       (rerun it with -S SEED -v).
 *   fuzz_host cycles  SO VARS GUID RESOURCES [-n N] [-k STEPS]     (for valgrind)
 *       instantiate, initialise, step, get/serialize/restore state, terminate, free.
 *   fuzz_host dlclose SO VARS GUID RESOURCES [-n N] [-k STEPS]
 *       dlopen/dlclose N times with an instance in between; resident memory printed.
 *   fuzz_host threads SO VARS GUID RESOURCES [-n INSTANCES] [-k STEPS]
 *       INSTANCES instances run serially, then on two threads: outputs compared bit for bit.
 *   fuzz_host long    SO VARS GUID RESOURCES [-T SECONDS] [-h STEP]
 *       one long run: resident memory along the run, non-finite outputs counted.
 *
 * VARS is a text file, one variable a line: "<R|I|B|S> <vr> <causality> <variability> <start|-> <name>"
 * (written from modelDescription.xml by tests/harness/harness.py). Results are printed
 * as "key value" lines for that script to read.
 *
 * The serialized state format (fmi/src/state.rs): magic "RAILFMU\0", u32 version,
 * u32 GUID length, GUID, u64 payload length, payload, u32 CRC-32 of everything before.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* ---- FMI 2.0 types (fmi2TypesPlatform.h / fmi2FunctionTypes.h) ---- */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef char fmi2Byte;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, int, fmi2String, fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, int);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;
enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending };

/* The functions, with an index for the status table. */
#define FUNCTIONS(X)                                                                                                                  \
    X(Instantiate, fmi2Component, (fmi2String, int, fmi2String, fmi2String, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean)) \
    X(FreeInstance, void, (fmi2Component))                                                                                            \
    X(SetDebugLogging, int, (fmi2Component, fmi2Boolean, size_t, const fmi2String *))                                                 \
    X(SetupExperiment, int, (fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real))                                  \
    X(EnterInitializationMode, int, (fmi2Component))                                                                                  \
    X(ExitInitializationMode, int, (fmi2Component))                                                                                   \
    X(Terminate, int, (fmi2Component))                                                                                                \
    X(Reset, int, (fmi2Component))                                                                                                    \
    X(GetReal, int, (fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *))                                                  \
    X(GetInteger, int, (fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *))                                            \
    X(GetBoolean, int, (fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *))                                            \
    X(GetString, int, (fmi2Component, const fmi2ValueReference *, size_t, fmi2String *))                                              \
    X(SetReal, int, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *))                                            \
    X(SetInteger, int, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *))                                      \
    X(SetBoolean, int, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Boolean *))                                      \
    X(SetString, int, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2String *))                                        \
    X(GetFMUstate, int, (fmi2Component, fmi2FMUstate *))                                                                              \
    X(SetFMUstate, int, (fmi2Component, fmi2FMUstate))                                                                                \
    X(FreeFMUstate, int, (fmi2Component, fmi2FMUstate *))                                                                             \
    X(SerializedFMUstateSize, int, (fmi2Component, fmi2FMUstate, size_t *))                                                           \
    X(SerializeFMUstate, int, (fmi2Component, fmi2FMUstate, fmi2Byte *, size_t))                                                      \
    X(DeSerializeFMUstate, int, (fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *))                                            \
    X(DoStep, int, (fmi2Component, fmi2Real, fmi2Real, fmi2Boolean))                                                                  \
    X(CancelStep, int, (fmi2Component))                                                                                               \
    X(GetStatus, int, (fmi2Component, int, int *))                                                                                    \
    X(GetRealStatus, int, (fmi2Component, int, fmi2Real *))                                                                           \
    X(GetBooleanStatus, int, (fmi2Component, int, fmi2Boolean *))                                                                     \
    X(SetRealInputDerivatives, int, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *, const fmi2Real *))       \
    X(GetRealOutputDerivatives, int, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *, fmi2Real *))

#define AS_ENUM(name, ret, args) F_##name,
enum { FUNCTIONS(AS_ENUM) F_COUNT };
#define AS_NAME(name, ret, args) "fmi2" #name,
static const char *FUNCTION_NAMES[] = {FUNCTIONS(AS_NAME)};
#define AS_FIELD(name, ret, args) ret(*name) args;
typedef struct {
    void *so;
    FUNCTIONS(AS_FIELD)
} Api;

static int load(Api *api, const char *path) {
    memset(api, 0, sizeof *api);
    api->so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!api->so) {
        fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
        return -1;
    }
#define AS_DLSYM(name, ret, args)                                         \
    *(void **)&api->name = dlsym(api->so, "fmi2" #name);                  \
    if (!api->name) {                                                     \
        fprintf(stderr, "%s does not export fmi2" #name "\n", path);     \
        return -1;                                                        \
    }
    FUNCTIONS(AS_DLSYM)
    return 0;
}

/* ---- the model's variables ---- */
typedef struct {
    char type; /* R I B S */
    fmi2ValueReference vr;
    char causality[24], variability[24], name[200];
    double start;
    int has_start;
    char start_text[512];
} Var;

typedef struct {
    const char *so_path, *guid, *resources;
    Var *vars;
    int nvars;
} Model;

static int read_vars(Model *m, const char *path) {
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        return -1;
    }
    char line[2048];
    int cap = 64;
    m->vars = calloc(cap, sizeof(Var));
    m->nvars = 0;
    while (fgets(line, sizeof line, f)) {
        Var v = {0};
        char start[512] = "";
        if (sscanf(line, "%c %u %23s %23s %511s %199s", &v.type, &v.vr, v.causality, v.variability, start, v.name) != 6) continue;
        if (strcmp(start, "-") != 0) {
            snprintf(v.start_text, sizeof v.start_text, "%s", start);
            char *end;
            v.start = strtod(start, &end);
            v.has_start = (*end == 0);
        }
        if (m->nvars == cap) m->vars = realloc(m->vars, sizeof(Var) * (cap *= 2));
        m->vars[m->nvars++] = v;
    }
    fclose(f);
    return m->nvars > 0 ? 0 : -1;
}

static int is_settable(const Var *v) { return !strcmp(v->causality, "parameter") || !strcmp(v->causality, "input"); }

/* Values the harness sets right after every instantiation it makes legally (-p NAME=VALUE):
 * a smaller catenary, so that initialisation costs less and sequences go deeper. */
typedef struct {
    const Var *var;
    double value;
} Preset;
static Preset presets[16];
static int npresets;

static int add_preset(const Model *m, const char *arg) {
    const char *eq = strchr(arg, '=');
    if (!eq || npresets == 16) return -1;
    for (int i = 0; i < m->nvars; i++)
        if (strlen(m->vars[i].name) == (size_t)(eq - arg) && !strncmp(m->vars[i].name, arg, eq - arg) && strchr("RI", m->vars[i].type)) {
            presets[npresets++] = (Preset){&m->vars[i], atof(eq + 1)};
            return 0;
        }
    return -1;
}

static int apply_presets(const Api *api, fmi2Component c) {
    for (int i = 0; i < npresets; i++) {
        const Var *v = presets[i].var;
        int r;
        if (v->type == 'R') {
            r = api->SetReal(c, &v->vr, 1, &presets[i].value);
        } else {
            int x = (int)presets[i].value;
            r = api->SetInteger(c, &v->vr, 1, &x);
        }
        if (r > fmi2Warning) return r;
    }
    return fmi2OK;
}

/* ---- randomness: splitmix64 ---- */
static uint64_t rng_state;
static uint64_t rnd(void) {
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static int below(int n) { return n > 0 ? (int)(rnd() % (uint64_t)n) : 0; }
static int chance(int percent) { return below(100) < percent; }

/* ---- the logger: formats every message (the FMU's format is "%s"), prints on -v ---- */
static int verbose;
static int selftest; /* -X: the host misbehaves itself, to show that the harness sees it */
static void logger(fmi2ComponentEnvironment env, fmi2String name, int status, fmi2String category, fmi2String message, ...) {
    (void)env;
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message ? message : "(null)", ap);
    va_end(ap);
    if (verbose) fprintf(stderr, "[%d] %s %s: %s\n", status, name ? name : "(null)", category ? category : "(null)", buf);
}
static fmi2CallbackFunctions CALLBACKS = {logger, calloc, free, NULL, NULL};

/* Status counts of all children, in memory shared with them. */
typedef struct {
    long status[F_COUNT][7]; /* 0..5, 6 = anything else */
    long ok_non_finite;      /* fmi2GetReal OK with a non-finite output after a step OK */
} Counts;
static Counts *counts;

static int last_status;
static int count(int f, int s) {
    last_status = s;
    if (counts) __atomic_fetch_add(&counts->status[f][(s >= 0 && s <= 5) ? s : 6], 1, __ATOMIC_RELAXED);
    return s;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static long rss_kib(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    long size = 0, resident = 0;
    if (f) {
        if (fscanf(f, "%ld %ld", &size, &resident) != 2) resident = 0;
        fclose(f);
    }
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/* ---- special values ---- */
static double special_real(const Var *v) {
    static const double specials[] = {0.0, -0.0, 1.0, -1.0, 1e308, -1e308, 1.7976931348623157e308, 2.2250738585072014e-308, 5e-324, -5e-324,
                                      1e12, -1e12, 1e-12, 2147483648.0, 4294967296.0, 1e6, -1e6, 0.5, 1e-308};
    switch (below(8)) {
    case 0: return NAN;
    case 1: return chance(50) ? INFINITY : -INFINITY;
    case 2: return -NAN;
    case 3:
    case 4: return specials[below((int)(sizeof specials / sizeof *specials))];
    case 5: return v->has_start ? v->start : 1.0;
    case 6: return (v->has_start ? v->start : 1.0) * ldexp(1.0, below(40) - 20) * (chance(20) ? -1 : 1);
    default: { /* random bits: any double, subnormals and NaN payloads included */
        uint64_t b = rnd();
        double d;
        memcpy(&d, &b, 8);
        return d;
    }
    }
}

static int special_int(const Var *v) {
    static const int specials[] = {0, 1, -1, 2, 3, 10, 100, 1000, 65536, 100000, 2147483647, -2147483647 - 1, 1000000, 2000};
    switch (below(4)) {
    case 0: return v->has_start ? (int)v->start + below(5) - 2 : 0;
    case 1: return (int)rnd();
    default: return specials[below((int)(sizeof specials / sizeof *specials))];
    }
}

static char long_string[1 << 20];
static char garbage[512];
static const char *fifo_path = "";

static const char *special_string(const Var *v) {
    static const char *specials[] = {"", "/dev/zero", "/dev/null", "/dev/stdin", "/", ".", "/nonexistent/x.prw", "/nonexistent/x.csv", "file:///dev/zero",
                                     "%s%s%s%n%n", "../../../../../../etc/passwd", "S1002", "UIC60", "manchester", "vehicles/../../../../etc/shadow",
                                     "\xff\xfe\xfd", "a\tb\nc", "resources/tangent.csv", "tangent.csv", "1e308", "NaN"};
    switch (below(6)) {
    case 0: return v->start_text[0] ? v->start_text : "";
    case 1: {
        int n = 1 + below((int)sizeof garbage - 1);
        for (int i = 0; i < n; i++) garbage[i] = (char)(1 + below(255));
        garbage[n] = 0;
        return garbage;
    }
    case 2: return long_string;
    case 3: return fifo_path;
    default: return specials[below((int)(sizeof specials / sizeof *specials))];
    }
}

/* ---- serialized states: mutations ---- */
static uint32_t crc32(const unsigned char *p, size_t n) {
    uint32_t crc = 0xFFFFFFFFu;
    while (n--) {
        crc ^= *p++;
        for (int k = 0; k < 8; k++) crc = (crc >> 1) ^ (0xEDB88320u & (uint32_t)-(int32_t)(crc & 1));
    }
    return ~crc;
}
static void reseal(unsigned char *b, size_t n) {
    if (n < 4) return;
    uint32_t c = crc32(b, n - 4);
    memcpy(b + n - 4, &c, 4);
}
/* Offset of the payload, or 0 when the envelope is not intact. */
static size_t payload_offset(const unsigned char *b, size_t n) {
    uint32_t glen;
    if (n < 16) return 0;
    memcpy(&glen, b + 12, 4);
    if ((size_t)glen + 24 + 4 > n) return 0;
    return 16 + glen + 8;
}

/* Mutates a serialized state in place (its size may shrink); returns a label. */
static const char *mutate(unsigned char *b, size_t *n) {
    size_t p0 = payload_offset(b, *n);
    switch (below(9)) {
    case 0: return "intact";
    case 1: *n = (size_t)below((int)*n); return "truncated";
    case 2: {
        int flips = 1 + below(4);
        for (int i = 0; i < flips; i++) b[below((int)*n)] ^= (unsigned char)(1u << below(8));
        return "bit-flipped";
    }
    case 3:
        for (size_t i = 0; i < *n; i++) b[i] = (unsigned char)rnd();
        return "random";
    case 4: { /* a crafted length with a valid checksum: a u64 that looks like one */
        if (!p0) return "intact";
        size_t cand[512];
        int nc = 0;
        for (size_t i = p0; i + 8 <= *n - 4 && nc < 512; i++) {
            uint64_t x;
            memcpy(&x, b + i, 8);
            if (x >= 1 && x < 1000000) cand[nc++] = i;
        }
        if (!nc) return "intact";
        static const uint64_t lengths[] = {1ull << 40, 1ull << 62, UINT64_MAX, UINT64_MAX / 8 + 1, 0, 1u << 31, 1u << 28};
        uint64_t x;
        size_t at = cand[below(nc)];
        memcpy(&x, b + at, 8);
        x = chance(60) ? lengths[below(7)] : x + (uint64_t)(below(5) - 2);
        memcpy(b + at, &x, 8);
        reseal(b, *n);
        return "crafted-length";
    }
    case 5: { /* crafted values (NaN, inf, huge) with a valid checksum */
        if (!p0 || *n < p0 + 12) return "intact";
        int k = 1 + below(3);
        for (int i = 0; i < k; i++) {
            size_t at = p0 + (size_t)below((int)(*n - 4 - p0 - 8 + 1));
            double d = chance(50) ? NAN : (chance(50) ? INFINITY : -1e308);
            memcpy(b + at, &d, 8);
        }
        reseal(b, *n);
        return "crafted-value";
    }
    case 6: { /* envelope fields rewritten, checksum valid */
        uint32_t v = (uint32_t)rnd();
        uint64_t big = rnd();
        if (*n < 24) return "intact";
        switch (below(3)) {
        case 0: memcpy(b + 8, &v, 4); break;       /* version */
        case 1: memcpy(b + 12, &v, 4); break;      /* GUID length */
        default:
            if (p0) memcpy(b + p0 - 8, &big, 8);   /* payload length */
        }
        reseal(b, *n);
        return "crafted-envelope";
    }
    case 7: /* another model's GUID, checksum valid */
        if (p0 > 20) b[16 + below((int)(p0 - 8 - 16))] ^= 0x01;
        reseal(b, *n);
        return "other-guid";
    default: { /* random bytes in the payload, resealed */
        if (!p0 || *n <= p0 + 4) return "intact";
        int k = 1 + below(16);
        for (int i = 0; i < k; i++) b[p0 + (size_t)below((int)(*n - 4 - p0))] = (unsigned char)rnd();
        reseal(b, *n);
        return "resealed-garbage";
    }
    }
}

/* ---- one fuzz sequence ---- */
enum { PH_NONE, PH_INSTANTIATED, PH_INIT, PH_STEP, PH_TERMINATED };
#define SLOTS 4

typedef struct {
    fmi2Component c;
    int phase;
    double t;
    fmi2FMUstate slot[SLOTS];
} Inst;

static const Var *pick_var(const Model *m, char type, int settable) {
    int idx[4096], k = 0;
    for (int i = 0; i < m->nvars && k < 4096; i++)
        if ((!type || m->vars[i].type == type) && (!settable || is_settable(&m->vars[i]))) idx[k++] = i;
    return k ? &m->vars[idx[below(k)]] : NULL;
}

static fmi2ValueReference pick_vr(const Model *m, char type, int settable) {
    if (chance(5)) {
        static const fmi2ValueReference wrong[] = {0xFFFFFFFFu, 0x7FFFFFFFu, 100000u, 4096u};
        return chance(50) ? wrong[below(4)] : (fmi2ValueReference)rnd();
    }
    const Var *v = pick_var(m, chance(5) ? 0 : type, settable);
    return v ? v->vr : 0;
}

static void check_outputs_finite(const Api *api, const Model *m, fmi2Component c) {
    for (int i = 0; i < m->nvars; i++) {
        const Var *v = &m->vars[i];
        if (v->type != 'R' || strcmp(v->causality, "output")) continue;
        double x;
        if (api->GetReal(c, &v->vr, 1, &x) == fmi2OK && !isfinite(x)) {
            if (counts) __atomic_fetch_add(&counts->ok_non_finite, 1, __ATOMIC_RELAXED);
            if (verbose) fprintf(stderr, "non-finite output %s = %g with fmi2OK\n", v->name, x);
        }
    }
}

static double default_step = 1e-3;
static long exits_left = 1000000; /* ExitInitializationMode calls a sequence may still make (-i) */

/* fmi2ExitInitializationMode, unless this sequence has spent its initialisations
 * (the PantographCatenary's and the RailVehicle's take a second or so each). */
static int exit_init(const Api *api, fmi2Component c) {
    if (c && exits_left <= 0) return fmi2Error;
    if (c) exits_left--;
    return count(F_ExitInitializationMode, api->ExitInitializationMode(c));
}

static void free_instance(const Api *api, Inst *in);

static void op_instantiate(const Api *api, const Model *m, Inst *in) {
    const char *name = "fuzz", *guid = m->guid, *res = m->resources;
    int type = 1, logging = chance(30);
    const fmi2CallbackFunctions *cb = &CALLBACKS;
    static fmi2CallbackFunctions no_logger = {NULL, calloc, free, NULL, NULL};
    if (chance(25)) switch (below(9)) {
        case 0: name = NULL; break;
        case 1: name = ""; break;
        case 2: type = chance(50) ? 0 : 7; break;
        case 3: guid = chance(50) ? NULL : "{00000000-0000-0000-0000-000000000000}"; break;
        case 4: res = NULL; break;
        case 5: res = chance(50) ? "file:///nonexistent/resources" : "http://example.com/resources"; break;
        case 6: cb = chance(50) ? NULL : &no_logger; break;
        case 7: name = long_string; break;
        default: res = chance(50) ? "file:///dev/zero" : "%s%n";
        }
    fmi2Component c = api->Instantiate(name, type, guid, res, cb, 0, logging);
    count(F_Instantiate, c ? fmi2OK : fmi2Error);
    if (c) {
        if (in->c) free_instance(api, in); /* one instance a slot: the old one goes */
        in->c = c;
        in->phase = PH_INSTANTIATED;
        in->t = 0.0;
    }
}

static void op_set(const Api *api, const Model *m, Inst *in) {
    fmi2Component c = chance(3) ? NULL : in->c;
    fmi2ValueReference vr[8];
    int n = chance(80) ? 1 : 1 + below(8);
    char type = "RRRIIBSS"[below(8)];
    for (int i = 0; i < n; i++) vr[i] = pick_vr(m, type, 1);
    const fmi2ValueReference *vrp = chance(2) ? NULL : vr;
    size_t nn = (size_t)n;
    if (chance(2)) nn = 0;
    if (type == 'R') {
        double v[8];
        for (int i = 0; i < n; i++) {
            const Var *var = pick_var(m, 'R', 1);
            v[i] = var ? special_real(var) : NAN;
        }
        count(F_SetReal, api->SetReal(c, vrp, nn, chance(2) ? NULL : v));
    } else if (type == 'I') {
        int v[8];
        for (int i = 0; i < n; i++) {
            const Var *var = pick_var(m, 'I', 1);
            v[i] = var ? special_int(var) : 0;
        }
        count(F_SetInteger, api->SetInteger(c, vrp, nn, chance(2) ? NULL : v));
    } else if (type == 'B') {
        static const int bools[] = {0, 1, 2, -1, 255};
        int v[8];
        for (int i = 0; i < n; i++) v[i] = bools[below(5)];
        count(F_SetBoolean, api->SetBoolean(c, vrp, nn, chance(2) ? NULL : v));
    } else {
        fmi2String v[8];
        for (int i = 0; i < n; i++) {
            const Var *var = pick_var(m, 'S', 1);
            v[i] = chance(3) ? NULL : (var ? special_string(var) : "");
        }
        count(F_SetString, api->SetString(c, vrp, nn, chance(2) ? NULL : v));
    }
}

static void op_get(const Api *api, const Model *m, Inst *in) {
    fmi2Component c = chance(3) ? NULL : in->c;
    fmi2ValueReference vr[16];
    int n = 1 + below(16);
    char type = "RRRRIBS"[below(7)];
    for (int i = 0; i < n; i++) vr[i] = pick_vr(m, type, 0);
    const fmi2ValueReference *vrp = chance(2) ? NULL : vr;
    union {
        double r[16];
        int i[16];
        fmi2String s[16];
    } out;
    void *outp = chance(2) ? NULL : &out;
    switch (type) {
    case 'R': count(F_GetReal, api->GetReal(c, vrp, n, outp)); break;
    case 'I': count(F_GetInteger, api->GetInteger(c, vrp, n, outp)); break;
    case 'B': count(F_GetBoolean, api->GetBoolean(c, vrp, n, outp)); break;
    default:
        if (count(F_GetString, api->GetString(c, vrp, n, outp)) <= fmi2Warning && outp)
            for (int i = 0; i < n; i++) /* the strings must be readable */
                if (out.s[i]) (void)strlen(out.s[i]);
    }
}

static void op_step(const Api *api, const Model *m, Inst *in) {
    double h = default_step, t = in->t;
    if (chance(15)) {
        static const double hs[] = {0.0, -1e-3, NAN, INFINITY, 1e9, 1e308, 5e-324, 1e-9, 0.0013, 0.1, 1.0, 10.0};
        h = hs[below(12)];
    }
    if (chance(5)) t = chance(50) ? t + 1.0 : NAN;
    int steps = chance(70) ? 1 : 1 + below(50);
    for (int k = 0; k < steps; k++) {
        int s = count(F_DoStep, api->DoStep(chance(2) ? NULL : in->c, t, h, chance(50)));
        if (s > fmi2Warning) break;
        t += h;
        in->t = t;
        if (k == steps - 1 && in->c && m) check_outputs_finite(api, m, in->c);
    }
}

static void op_state(const Api *api, Inst *in, Inst *other) {
    int s = below(SLOTS);
    fmi2Component c = chance(3) ? NULL : in->c;
    switch (below(6)) {
    case 0: count(F_GetFMUstate, api->GetFMUstate(c, chance(3) ? NULL : &in->slot[s])); break;
    case 1: count(F_SetFMUstate, api->SetFMUstate(c, in->slot[s])); break;
    case 2: /* a state of another instance of the same model */
        if (other->c) count(F_SetFMUstate, api->SetFMUstate(c, other->slot[s]));
        break;
    case 3:
        if (in->c) count(F_FreeFMUstate, api->FreeFMUstate(in->c, &in->slot[s]));
        break;
    default: { /* serialize (this instance's or the other's), mutate, deserialize */
        Inst *src = (other->c && chance(30)) ? other : in;
        fmi2FMUstate st = src->slot[s];
        size_t size = 0;
        if (!src->c || !st) {
            if (!src->c) break;
            if (count(F_GetFMUstate, api->GetFMUstate(src->c, &src->slot[s])) > fmi2Warning) break;
            st = src->slot[s];
        }
        if (count(F_SerializedFMUstateSize, api->SerializedFMUstateSize(src->c, st, &size)) > fmi2Warning || size > (64u << 20)) break;
        unsigned char *buf = malloc(size + 16);
        if (chance(5)) { /* a buffer too small for it */
            count(F_SerializeFMUstate, api->SerializeFMUstate(src->c, st, (fmi2Byte *)buf, size / 2));
            free(buf);
            break;
        }
        if (count(F_SerializeFMUstate, api->SerializeFMUstate(src->c, st, (fmi2Byte *)buf, size)) > fmi2Warning) {
            free(buf);
            break;
        }
        size_t n = size;
        mutate(buf, &n);
        int target = below(SLOTS);
        fmi2FMUstate *into = chance(50) ? &in->slot[target] : &(fmi2FMUstate){NULL};
        int r = count(F_DeSerializeFMUstate, api->DeSerializeFMUstate(c, (const fmi2Byte *)buf, n, into));
        free(buf);
        if (r <= fmi2Warning && into != &in->slot[target] && *into && in->c) count(F_FreeFMUstate, api->FreeFMUstate(in->c, into));
        if (r <= fmi2Warning && chance(70) && in->c && in->slot[target]) {
            if (count(F_SetFMUstate, api->SetFMUstate(in->c, in->slot[target])) <= fmi2Warning) {
                op_step(api, NULL, in); /* step from the restored state, without the output check */
            }
        }
    }
    }
}

static void op_misc(const Api *api, const Model *m, Inst *in) {
    fmi2Component c = chance(3) ? NULL : in->c;
    (void)m;
    int kind = below(6) - 1;
    switch (below(8)) {
    case 0: {
        int v;
        count(F_GetStatus, api->GetStatus(c, kind, &v));
        break;
    }
    case 1: {
        double v;
        count(F_GetRealStatus, api->GetRealStatus(c, kind, chance(5) ? NULL : &v));
        break;
    }
    case 2: {
        int v;
        count(F_GetBooleanStatus, api->GetBooleanStatus(c, kind, chance(5) ? NULL : &v));
        break;
    }
    case 3: count(F_CancelStep, api->CancelStep(c)); break;
    case 4: {
        fmi2String cats[4] = {"logAll", chance(50) ? NULL : "nonexistent", garbage, "logStatusDiscard"};
        size_t n = (size_t)below(5);
        count(F_SetDebugLogging, api->SetDebugLogging(c, below(3), n, chance(5) ? NULL : cats));
        break;
    }
    case 5: {
        fmi2ValueReference vr = 0;
        int order = 1;
        double v = 0;
        count(F_SetRealInputDerivatives, api->SetRealInputDerivatives(c, &vr, 1, &order, &v));
        count(F_GetRealOutputDerivatives, api->GetRealOutputDerivatives(c, &vr, 1, &order, &v));
        break;
    }
    case 6: {
        double tol = chance(50) ? 1e-6 : special_real(&(Var){.has_start = 1, .start = 1e-6});
        double start = chance(70) ? 0.0 : special_real(&(Var){.has_start = 1, .start = 0.0});
        double stop = chance(50) ? 10.0 : special_real(&(Var){.has_start = 1, .start = 10.0});
        count(F_SetupExperiment, api->SetupExperiment(c, chance(50), tol, start, chance(50), stop));
        if (c && start == start) in->t = start;
        break;
    }
    default: count(F_Reset, api->Reset(c)); if (c) in->phase = PH_INSTANTIATED, in->t = 0.0;
    }
}

static void free_instance(const Api *api, Inst *in) {
    for (int s = 0; s < SLOTS; s++)
        if (in->slot[s]) count(F_FreeFMUstate, api->FreeFMUstate(in->c, &in->slot[s])), in->slot[s] = NULL;
    api->FreeInstance(in->c);
    count(F_FreeInstance, fmi2OK);
    in->c = NULL;
    in->phase = PH_NONE;
}

/* The call a well-behaved importer makes next (with a few bad values on the way). */
static void legal_op(const Api *api, const Model *m, Inst *in, Inst *other) {
    switch (in->phase) {
    case PH_INSTANTIATED:
        if (chance(90)) apply_presets(api, in->c);
        if (chance(50)) {
            count(F_SetupExperiment, api->SetupExperiment(in->c, 0, 0, 0.0, 0, 0));
            in->t = 0.0;
        }
        if (chance(40)) op_set(api, m, in);
        if (last_status <= fmi2Warning && count(F_EnterInitializationMode, api->EnterInitializationMode(in->c)) <= fmi2Warning) in->phase = PH_INIT;
        break;
    case PH_INIT:
        if (chance(30)) op_set(api, m, in);
        if (last_status <= fmi2Warning && exit_init(api, in->c) <= fmi2Warning) in->phase = PH_STEP;
        break;
    case PH_STEP:
        switch (below(10)) {
        case 0: case 1: op_set(api, m, in); break;
        case 2: op_get(api, m, in); break;
        case 3: op_state(api, in, other); break;
        case 4: if (chance(20)) { count(F_Terminate, api->Terminate(in->c)); in->phase = PH_TERMINATED; return; } /* fall through */
        default: op_step(api, m, in);
        }
        break;
    default:
        if (chance(50)) {
            count(F_Reset, api->Reset(in->c));
            in->phase = PH_INSTANTIATED;
            in->t = 0.0;
        } else {
            free_instance(api, in);
        }
        return;
    }
    if (last_status >= fmi2Error) in->phase = PH_TERMINATED; /* most likely in the Error state: reset or free it */
}

/* The next call: with probability `legal` the one a well-behaved importer makes next. */
static void op(const Api *api, const Model *m, Inst *in, Inst *other, int legal) {
    if (in->c && chance(legal)) return legal_op(api, m, in, other);
    if (!in->c && chance(70)) return op_instantiate(api, m, in);
    switch (below(13)) {
    case 0: op_instantiate(api, m, in); return;
    case 1: case 2: op_set(api, m, in); return;
    case 3: op_get(api, m, in); return;
    case 4: case 5: op_step(api, m, in); return;
    case 6: case 7: op_state(api, in, other); return;
    case 8: op_misc(api, m, in); return;
    case 9: count(F_EnterInitializationMode, api->EnterInitializationMode(chance(3) ? NULL : in->c)); return;
    case 10: exit_init(api, chance(3) ? NULL : in->c); return;
    case 11: count(F_Terminate, api->Terminate(chance(3) ? NULL : in->c)); return;
    default:
        if (in->c) {
            free_instance(api, in);
        } else {
            api->FreeInstance(NULL);
            count(F_FreeInstance, fmi2OK);
        }
    }
}

/* One sequence; `prepared` (may be NULL) is an initialised instance it may start from. */
static void sequence(const Api *api, const Model *m, uint64_t seed, int length, fmi2Component prepared, int prepared_percent) {
    rng_state = seed;
    Inst a = {0}, b = {0};
    int legal = chance(60) ? 85 : 30; /* mostly-legal or chaotic */
    if (prepared && chance(prepared_percent)) {
        a.c = prepared;
        a.phase = PH_STEP;
    } else {
        op_instantiate(api, m, &a);
    }
    for (int i = 0; i < length; i++) {
        int second = chance(15);
        op(api, m, second ? &b : &a, second ? &a : &b, legal);
    }
    Inst *both[2] = {&a, &b};
    for (int k = 0; k < 2; k++) {
        Inst *in = both[k];
        if (!in->c) continue;
        if (chance(80)) count(F_Terminate, api->Terminate(in->c));
        for (int s = 0; s < SLOTS; s++)
            if (in->slot[s]) count(F_FreeFMUstate, api->FreeFMUstate(in->c, &in->slot[s]));
        api->FreeInstance(in->c);
    }
}

/* ---- modes ---- */
typedef struct {
    long n, length, jobs, mib, seconds, steps, prepared, exits;
    uint64_t seed, exact;
    double T, h;
} Options;

static fmi2Component start(const Api *api, const Model *m, const char *name);

static int mode_fuzz(const Api *api, const Model *m, const Options *o) {
    /* Initialised once here, inherited by every child (fork copies it): no thread runs in the FMU. */
    fmi2Component prepared = o->prepared > 0 ? start(api, m, "prepared") : NULL;
    if (o->prepared > 0 && !prepared) return fprintf(stderr, "the prepared instance does not initialise\n"), 2;
    counts = mmap(NULL, sizeof(Counts), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (counts == MAP_FAILED) return perror("mmap"), 2;
    memset(counts, 0, sizeof *counts);
    /* A sequence that outlives the alarm runs once more, alone: a hang is one that hangs
     * twice (a loaded machine can starve a child for seconds; a real hang repeats,
     * every sequence being a function of its seed). */
    typedef struct {
        uint64_t seed;
        long index;
        int attempt;
        pid_t pid;
    } Task;
    long crashes = 0, hangs = 0, retried = 0, exits = 0, done = 0, running = 0, total = o->n, next = 0, nretry = 0;
    long signals[65] = {0};
    Task slots[64] = {{0}}, retry[1024];
    double started = now();
    fflush(stdout);
    while (done < total) {
        while (next < total && running < (next < o->n ? o->jobs : 1)) { /* retries run alone */
            Task t = next < o->n ? (Task){o->exact ? o->exact : o->seed * 1000003ull + (uint64_t)next, next, 0, 0} : retry[next - o->n];
            pid_t pid = fork();
            if (pid < 0) return perror("fork"), 2;
            if (pid == 0) {
                struct rlimit lim = {(rlim_t)o->mib << 20, (rlim_t)o->mib << 20};
                setrlimit(RLIMIT_AS, &lim);
                alarm((unsigned)o->seconds);
                exits_left = o->exits;
                if (selftest) switch (t.index % 3) {
                    case 0: raise(SIGSEGV); break;
                    case 1: pause(); break; /* until the alarm */
                    default: abort();
                    }
                sequence(api, m, t.seed, (int)o->length, prepared, (int)o->prepared);
                _exit(0);
            }
            int slot = 0;
            while (slot < 63 && slots[slot].pid > 0) slot++;
            t.pid = pid;
            slots[slot] = t;
            running++;
            next++;
        }
        int st;
        pid_t pid = wait(&st);
        if (pid < 0) return perror("wait"), 2;
        int slot = 0;
        while (slot < 63 && slots[slot].pid != pid) slot++;
        Task t = slots[slot];
        slots[slot].pid = 0;
        running--;
        done++;
        unsigned long long seed = (unsigned long long)t.seed;
        if (WIFSIGNALED(st)) {
            int sig = WTERMSIG(st);
            if (sig == SIGALRM && t.attempt == 0 && nretry < 1024) {
                retried++;
                printf("slow seed %llu: over %ld s, run again alone\n", seed, o->seconds);
                t.attempt = 1;
                retry[nretry++] = t;
                total++;
            } else if (sig == SIGALRM) {
                hangs++;
                printf("hang seed %llu\n", seed);
            } else {
                crashes++;
                if (sig < 65) signals[sig]++;
                printf("crash seed %llu signal %d (%s)\n", seed, sig, strsignal(sig));
            }
        } else if (WEXITSTATUS(st) != 0) {
            exits++;
            printf("exit seed %llu status %d\n", seed, WEXITSTATUS(st));
        }
    }
    if (prepared) api->FreeInstance(prepared);
    printf("sequences %ld\ncrashes %ld\nhangs %ld\nretried %ld\nbad_exits %ld\nseconds %.2f\nok_non_finite %ld\n", o->n, crashes, hangs, retried, exits,
           now() - started, counts->ok_non_finite);
    for (int s = 1; s < 65; s++)
        if (signals[s]) printf("signal %d %ld\n", s, signals[s]);
    for (int f = 0; f < F_COUNT; f++) {
        long total = 0;
        for (int s = 0; s < 7; s++) total += counts->status[f][s];
        if (!total) continue;
        printf("status %s", FUNCTION_NAMES[f]);
        for (int s = 0; s < 7; s++) printf(" %ld", counts->status[f][s]);
        printf("\n");
    }
    return (crashes || hangs || exits) ? 1 : 0;
}

/* A legal life: instantiate, initialise, `steps` steps; NULL on failure. */
static fmi2Component start(const Api *api, const Model *m, const char *name) {
    fmi2Component c = api->Instantiate(name, 1, m->guid, m->resources, &CALLBACKS, 0, 0);
    if (!c) return NULL;
    if (apply_presets(api, c) > fmi2Warning || api->SetupExperiment(c, 0, 0, 0.0, 0, 0) > fmi2Warning || api->EnterInitializationMode(c) > fmi2Warning ||
        api->ExitInitializationMode(c) > fmi2Warning) {
        api->FreeInstance(c);
        return NULL;
    }
    return c;
}

static int outputs(const Model *m, fmi2ValueReference *vr) {
    int n = 0;
    for (int i = 0; i < m->nvars; i++)
        if (m->vars[i].type == 'R' && !strcmp(m->vars[i].causality, "output")) vr[n++] = m->vars[i].vr;
    return n;
}

/* The first Real input: what the thread test varies between instances. */
static const Var *first_input(const Model *m) {
    for (int i = 0; i < m->nvars; i++)
        if (m->vars[i].type == 'R' && !strcmp(m->vars[i].causality, "input") && m->vars[i].has_start) return &m->vars[i];
    return NULL;
}

static int mode_cycles(const Api *api, const Model *m, const Options *o) {
    fmi2ValueReference *vr = calloc(m->nvars, sizeof *vr);
    double *y = calloc(m->nvars, sizeof *y);
    int ny = outputs(m, vr), failures = 0;
    /* error paths: wrong GUID, an illegal call, a garbage state */
    count(F_Instantiate, api->Instantiate("x", 1, "{wrong}", m->resources, &CALLBACKS, 0, 1) ? fmi2OK : fmi2Error);
    for (long k = 0; k < o->n; k++) {
        fmi2Component c = start(api, m, "cycle");
        if (!c) {
            failures++;
            continue;
        }
        for (long i = 0; i < o->steps; i++) api->DoStep(c, i * default_step, default_step, 1);
        api->GetReal(c, vr, ny, y);
        fmi2FMUstate s = NULL, s2 = NULL;
        size_t size = 0;
        api->GetFMUstate(c, &s);
        api->SerializedFMUstateSize(c, s, &size);
        unsigned char *buf = malloc(size);
        api->SerializeFMUstate(c, s, (fmi2Byte *)buf, size);
        api->DeSerializeFMUstate(c, (fmi2Byte *)buf, size, &s2);
        api->SetFMUstate(c, s2);
        buf[size / 2] ^= 0x40;
        api->DeSerializeFMUstate(c, (fmi2Byte *)buf, size, &s2); /* refused: checksum */
        free(buf);
        api->DoStep(c, 0.0, -1.0, 1); /* refused: negative step */
        api->FreeFMUstate(c, &s);
        api->FreeFMUstate(c, &s2);
        api->Terminate(c);
        api->FreeInstance(c);
    }
    if (selftest) { /* a lost block and a read past the end of one */
        volatile char *lost = malloc(64), *small = malloc(8);
        volatile size_t past = 8; /* hidden from the compiler's bounds warning */
        lost[0] = small[past];
        lost = NULL;
        free((void *)small);
    }
    printf("cycles %ld\nfailures %d\n", o->n, failures);
    free(vr);
    free(y);
    return failures ? 1 : 0;
}

static int mode_dlclose(const Model *m, const Options *o) {
    long rss_first = 0, rss_last = 0, rss_max = 0, unloaded = 0;
    for (long k = 0; k < o->n; k++) {
        Api api;
        if (load(&api, m->so_path)) return 2;
        fmi2Component c = start(&api, m, "dl");
        if (!c) return fprintf(stderr, "instantiation failed in cycle %ld\n", k), 1;
        for (long i = 0; i < o->steps; i++) api.DoStep(c, i * default_step, default_step, 1);
        api.Terminate(c);
        api.FreeInstance(c);
        if (dlclose(api.so)) return fprintf(stderr, "dlclose: %s\n", dlerror()), 1;
        void *still = dlopen(m->so_path, RTLD_NOW | RTLD_NOLOAD); /* NULL once the binary is unmapped */
        if (still) dlclose(still);
        else unloaded++;
        long r = rss_kib();
        if (k == o->n / 2) rss_first = r; /* warmed up: every page touched once */
        rss_last = r;
        if (r > rss_max) rss_max = r;
    }
    printf("cycles %ld\nunloaded %ld\nrss_half_kib %ld\nrss_last_kib %ld\nrss_max_kib %ld\n", o->n, unloaded, rss_first, rss_last, rss_max);
    return 0;
}

typedef struct {
    const Api *api;
    const Model *m;
    int first, stride, count, steps, ny;
    fmi2ValueReference *vr;
    double *record; /* [instance][step][output] */
    int failed;
} Work;

/* Runs instances first, first+stride, ... interleaved step by step, recording every output. */
static void *run_instances(void *arg) {
    Work *w = arg;
    const Var *u = first_input(w->m);
    fmi2Component c[64] = {0};
    for (int i = w->first; i < w->count; i += w->stride) {
        char name[32];
        snprintf(name, sizeof name, "inst%d", i);
        if (!(c[i] = start(w->api, w->m, name))) w->failed = 1;
    }
    for (int k = 0; k < w->steps && !w->failed; k++)
        for (int i = w->first; i < w->count; i += w->stride) {
            if (u) {
                double v = u->start + 0.01 * i * (fabs(u->start) > 1 ? fabs(u->start) : 1.0);
                w->api->SetReal(c[i], &u->vr, 1, &v);
            }
            if (w->api->DoStep(c[i], k * default_step, default_step, 1) > fmi2Warning) w->failed = 1;
            w->api->GetReal(c[i], w->vr, w->ny, w->record + ((size_t)i * w->steps + k) * w->ny);
        }
    for (int i = w->first; i < w->count; i += w->stride)
        if (c[i]) w->api->Terminate(c[i]), w->api->FreeInstance(c[i]);
    return NULL;
}

static int mode_threads(const Api *api, const Model *m, const Options *o) {
    int count_ = (int)(o->n > 64 ? 64 : o->n), steps = (int)o->steps;
    fmi2ValueReference *vr = calloc(m->nvars, sizeof *vr);
    int ny = outputs(m, vr);
    size_t size = (size_t)count_ * steps * ny;
    double *serial = calloc(size, sizeof(double)), *parallel = calloc(size, sizeof(double));
    int failed = 0;
    for (int i = 0; i < count_; i++) { /* serial: one instance after the other */
        Work w = {api, m, i, count_, i + 1, steps, ny, vr, serial, 0};
        run_instances(&w);
        failed |= w.failed;
    }
    Work w[2];
    pthread_t th[2];
    for (int t = 0; t < 2; t++) {
        w[t] = (Work){api, m, t, 2, count_, steps, ny, vr, parallel, 0};
        pthread_create(&th[t], NULL, run_instances, &w[t]);
    }
    for (int t = 0; t < 2; t++) pthread_join(th[t], NULL), failed |= w[t].failed;
    long differ = 0, distinct = 0;
    for (size_t k = 0; k < size; k++) differ += memcmp(&serial[k], &parallel[k], sizeof(double)) != 0;
    /* the instances must differ from each other, else the comparison proves less */
    for (int i = 1; i < count_; i++)
        distinct += memcmp(serial + (size_t)i * steps * ny, serial, (size_t)steps * ny * sizeof(double)) != 0;
    printf("instances %d\nsteps %d\noutputs %d\nvalues %zu\ndiffering %ld\ndistinct_instances %ld\nfailed %d\n", count_, steps, ny, size, differ, distinct + 1,
           failed);
    return (differ || failed) ? 1 : 0;
}

static int mode_long(const Api *api, const Model *m, const Options *o) {
    fmi2ValueReference *vr = calloc(m->nvars, sizeof *vr);
    double *y = calloc(m->nvars, sizeof *y);
    int ny = outputs(m, vr);
    fmi2Component c = start(api, m, "long");
    if (!c) return fprintf(stderr, "initialisation failed\n"), 1;
    long n = (long)llround(o->T / o->h), k, non_finite = 0, checks = 0, samples = 0;
    long *rss = calloc((size_t)n / 1000 + 2, sizeof *rss); /* every 1000 steps */
    int last = fmi2OK;
    double started = now();
    for (k = 0; k < n; k++) {
        last = api->DoStep(c, k * o->h, o->h, 1);
        if (last > fmi2Warning) break;
        if (k % 100 == 0 || k == n - 1) {
            api->GetReal(c, vr, ny, y);
            checks++;
            for (int i = 0; i < ny; i++) non_finite += !isfinite(y[i]);
        }
        if (k % 1000 == 0) rss[samples++] = rss_kib();
    }
    int terminated = 0;
    if (last == fmi2Discard) api->GetBooleanStatus(c, 3 /* fmi2Terminated */, &terminated);
    /* resident memory after a tenth of the run (warmed up) against the rest of it */
    long rss_end = rss_kib(), rss_warm = samples ? rss[samples / 10] : rss_end, rss_max = rss_end;
    for (long i = samples / 10; i < samples; i++)
        if (rss[i] > rss_max) rss_max = rss[i];
    free(rss);
    printf("steps %ld\nsimulated %.6f\nlast_status %d\nterminated %d\nwall %.2f\nchecks %ld\nnon_finite %ld\nrss_warm_kib %ld\nrss_end_kib %ld\nrss_max_kib %ld\n", k,
           k * o->h, last, terminated, now() - started, checks, non_finite, rss_warm, rss_end, rss_max);
    api->Terminate(c);
    api->FreeInstance(c);
    free(vr);
    free(y);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: %s fuzz|cycles|dlclose|threads|long SO VARS GUID RESOURCES [options]\n", argv[0]);
        return 2;
    }
    const char *mode = argv[1];
    const char *preset_args[16];
    int npreset_args = 0;
    Model m = {argv[2], argv[4], argv[5], NULL, 0};
    if (read_vars(&m, argv[3])) return fprintf(stderr, "no variables in %s\n", argv[3]), 2;
    Options o = {.n = 100, .length = 40, .jobs = 1, .mib = 2048, .seconds = 10, .steps = 20, .prepared = 80, .exits = 1000000, .seed = 1, .T = 10, .h = 1e-3};
    for (int i = 6; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : "0";
        if (!strcmp(a, "-v")) { verbose = 1; continue; }
        if (!strcmp(a, "-X")) { selftest = 1; continue; }
        i++;
        if (!strcmp(a, "-n")) o.n = atol(v);
        else if (!strcmp(a, "-s")) o.seed = strtoull(v, NULL, 10);
        else if (!strcmp(a, "-S")) o.exact = strtoull(v, NULL, 10), o.n = 1;
        else if (!strcmp(a, "-j")) o.jobs = atol(v) < 1 ? 1 : (atol(v) > 64 ? 64 : atol(v));
        else if (!strcmp(a, "-l")) o.length = atol(v);
        else if (!strcmp(a, "-m")) o.mib = atol(v);
        else if (!strcmp(a, "-t")) o.seconds = atol(v);
        else if (!strcmp(a, "-k")) o.steps = atol(v);
        else if (!strcmp(a, "-P")) o.prepared = atol(v);
        else if (!strcmp(a, "-i")) o.exits = atol(v);
        else if (!strcmp(a, "-T")) o.T = atof(v);
        else if (!strcmp(a, "-h")) o.h = atof(v);
        else if (!strcmp(a, "-f")) fifo_path = v;
        else if (!strcmp(a, "-d")) default_step = atof(v);
        else if (!strcmp(a, "-p") && npreset_args < 16) preset_args[npreset_args++] = v;
        else return fprintf(stderr, "unknown option %s\n", a), 2;
    }
    memset(long_string, 'A', sizeof long_string - 1);
    for (int i = 0; i < npreset_args; i++)
        if (add_preset(&m, preset_args[i])) return fprintf(stderr, "-p %s: not NAME=VALUE of a Real or Integer variable\n", preset_args[i]), 2;
    if (!strcmp(mode, "dlclose")) return mode_dlclose(&m, &o);
    Api api;
    if (load(&api, m.so_path)) return 2;
    int rc;
    if (!strcmp(mode, "fuzz")) rc = mode_fuzz(&api, &m, &o);
    else if (!strcmp(mode, "cycles")) rc = mode_cycles(&api, &m, &o);
    else if (!strcmp(mode, "threads")) rc = mode_threads(&api, &m, &o);
    else if (!strcmp(mode, "long")) rc = mode_long(&api, &m, &o);
    else return fprintf(stderr, "unknown mode %s\n", mode), 2;
    free(m.vars);
    return rc;
}
