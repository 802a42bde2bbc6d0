// Unit tests: HESSI Table 7-1 command parameter table (seed Sec 7.1; digest H Sec 3).
// Requirements: HESSI-7.1-R1 (uplinkable, whole table or one at a time, defaults and ranges),
// HESSI-7.1-R2 (row n = HESSI-7.1-P<nn>; out-of-range uplinks rejected), HESSI-6.6-R10.
// Expected values are typed in from the seed Table 7-1 / digest H Sec 3, not taken from the code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

extern "C" {
#include "hessi_params.h"
}

namespace {

struct ExpectedRow {
    int id;
    const char *name;
    double def;
    double min;
    double max;
    int is_int;
};

// Transcribed from seed Table 7-1 (rows 1..42) and digest H Sec 3 additions (43..55).
const ExpectedRow kRows[] = {
    {1, "MODE_COMMAND", 1, 1, 5, 1},
    {2, "CSS_THRESH", 0.0005, 0, 0.001, 0},
    {3, "FSS_BIAS_X", 0, -1, 1, 0},
    {4, "FSS_BIAS_Y", 0, -1, 1, 0},
    {5, "MAG_BIAS_X", 0, -0.0001, 0.0001, 0},
    {6, "MAG_BIAS_Y", 0, -0.0001, 0.0001, 0},
    {7, "SAS_DELAY", 2.5, 0, 5.0, 0},
    {8, "TQR_COMP11", 0, -20, 20, 0},
    {9, "TQR_COMP12", 0, -20, 20, 0},
    {10, "TQR_COMP13", 0, -20, 20, 0},
    {11, "TQR_COMP21", 0, -20, 20, 0},
    {12, "TQR_COMP22", 0, -20, 20, 0},
    {13, "TQR_COMP23", 0, -20, 20, 0},
    {14, "TQR_COMP31", 0, -20, 20, 0},
    {15, "TQR_COMP32", 0, -20, 20, 0},
    {16, "TQR_COMP33", 0, -20, 20, 0},
    {17, "TQR_SAT_HIGH", 60, 0, 100, 0},
    {18, "TQR_SAT_POINT_LOW", 30, 0, 100, 0},
    {19, "TQR_SAT_SPIN_LOW", 10, 0, 100, 0},
    {20, "ACQ_SPIN_COM", 0.035, 0, 0.1, 0},
    {21, "NORM_SPIN_COM", 1.57, 0, 2, 0},
    {22, "ACQ_GAIN", 1.0e11, 0, 1.0e11, 0},
    {23, "COARSE_PREC_GAIN", 1.0e4, 0, 1.0e6, 0},
    {24, "FINE_PREC_GAIN", 1.5, 0, 5, 0},
    {25, "FINE_NUT_GAIN", 4.5, 0, 20, 0},
    {26, "SPIN_GAIN", 1, 0, 10, 0},
    {27, "POINT_HIGH", 0.001745, 0, 0.004, 0},
    {28, "POINT_LOW", 0.0008725, 0, 0.002, 0},
    {29, "POINT_CHECK", 1, 0, 1, 1},
    {30, "DELTA_SPIN_HIGH", 0.1, 0, 0.4, 0},
    {31, "DELTA_SPIN_LOW", 0.05, 0, 0.2, 0},
    {32, "SPIN_CHECK", 1, 0, 1, 1},
    {33, "POINT_ACQ2NORM", 0.0873, 0, 0.2, 0},
    {34, "POINT_PREC2NORM", 0.0035, 0, 0.01, 0},
    {35, "POINT_NORM2IDLE", 0.0088, 0, 0.01, 0},
    {36, "POINT_SPIN2NORM", 0.0035, 0, 0.01, 0},
    {37, "RATE_ACQ2NORM", 0.0126, 0, 0.1, 0},
    {38, "DRATE_PREC2NORM", 0.05, 0, 0.5, 0},
    {39, "DRATE_NORM2IDLE", 0.15, 0, 0.5, 0},
    {40, "DRATE_SPIN2NORM", 0.05, 0, 0.5, 0},
    {41, "TIME_ACQ2NORM", 600, 0, 1800, 0},
    {42, "TIME_ACQ2PREC", 9000, 0, 11000, 0},
    {43, "A_LP_MAG", 15.708, 0, 25, 0},
    {44, "A_F_LOW", 1.0, 0, 10, 0},
    {45, "A_F_HIGH", 10.0, 0, 50, 0},
    {46, "SF_CSS", 1.3e-3, 0.5e-3, 2e-3, 0},
    {47, "SF_TQR", 0.25 / 60.0, 0, 0.01, 0},
    {48, "MAG_BIAS_Z", 0, -1e-4, 1e-4, 0},
    {49, "POINT_PREC2IDLE", 0.0873, 0, 0.2, 0},
    {50, "SPIN_EST_HYST", 6.7e-7, 0, 5e-6, 0},
    {51, "SPIN_EST_BPERP_MIN", 5.0e-6, 0, 2e-5, 0},
    {52, "FSS_ALPHA0", 0, -0.01, 0.01, 0},
    {53, "FSS_BETA0", 0, -0.01, 0.01, 0},
    {54, "SPIN_CTRL_ECLIPSE_ONLY", 0, 0, 1, 1},
    {55, "TQR_I_MAX", 0.25, 0, 0.25, 0},
    {56, "ACQ_REBOOT_RATE", 0.5, 0, 2.0, 0},  // project deviation D-041
    {57, "SPIN_SUN_GATE_BETA", 0.0175, 0, 0.1745, 0},  // project deviation D-042 (1.0 deg; 0 = the spec)
    {58, "TIME_BETA_PERSIST", 4.0, 0, 60.0, 0},  // project deviation D-140 (60 s / 15 rpm; 0 = the spec)
};

bool SameTable(const hessi_params_t &a, const hessi_params_t &b)
{
    return std::memcmp(&a, &b, sizeof(a)) == 0;
}

// Put the consistency partner of `id` where `value` for `id` is consistent
// (POINT_LOW <= POINT_HIGH, DELTA_SPIN_LOW <= DELTA_SPIN_HIGH).
void MakeRoomFor(hessi_params_t *p, int id, double value)
{
    if (id == HESSI_P_POINT_LOW && value > p->v[HESSI_P_POINT_HIGH]) {
        p->v[HESSI_P_POINT_HIGH] = 0.004;
    }
    if (id == HESSI_P_POINT_HIGH && value < p->v[HESSI_P_POINT_LOW]) {
        p->v[HESSI_P_POINT_LOW] = 0.0;
    }
    if (id == HESSI_P_DELTA_SPIN_LOW && value > p->v[HESSI_P_DELTA_SPIN_HIGH]) {
        p->v[HESSI_P_DELTA_SPIN_HIGH] = 0.4;
    }
    if (id == HESSI_P_DELTA_SPIN_HIGH && value < p->v[HESSI_P_DELTA_SPIN_LOW]) {
        p->v[HESSI_P_DELTA_SPIN_LOW] = 0.0;
    }
}

}  // namespace

// HESSI-7.1-R1, HESSI-7.1-R2: ids, names, defaults, ranges and types match Table 7-1 + additions.
TEST(HessiParams, TableMatchesTable71_HESSI_7_1_R1_R2)
{
    ASSERT_EQ(HESSI_PARAM_COUNT, 59);
    ASSERT_EQ(sizeof(kRows) / sizeof(kRows[0]), 58u);
    EXPECT_EQ(HESSI_PARAM_DEFS[0].name, nullptr);
    for (const ExpectedRow &r : kRows) {
        const hessi_param_def_t &d = HESSI_PARAM_DEFS[r.id];
        SCOPED_TRACE(r.name);
        EXPECT_EQ(d.id, r.id);
        ASSERT_NE(d.name, nullptr);
        EXPECT_EQ(std::string(d.name), std::string(r.name));
        EXPECT_DOUBLE_EQ(d.def, r.def);
        EXPECT_DOUBLE_EQ(d.min, r.min);
        EXPECT_DOUBLE_EQ(d.max, r.max);
        EXPECT_EQ(d.is_int, r.is_int);
        EXPECT_NE(d.unit, nullptr);
    }
}

// Enumerator values are the Table 7-1 row numbers (spot checks incl. the TQR_COMP row-major order).
TEST(HessiParams, EnumeratorsAreRowNumbers_HESSI_7_1_R2)
{
    EXPECT_EQ(HESSI_P_MODE_COMMAND, 1);
    EXPECT_EQ(HESSI_P_CSS_THRESH, 2);
    EXPECT_EQ(HESSI_P_TQR_COMP11, 8);
    EXPECT_EQ(HESSI_P_TQR_COMP13, 10);
    EXPECT_EQ(HESSI_P_TQR_COMP21, 11);
    EXPECT_EQ(HESSI_P_TQR_COMP33, 16);
    EXPECT_EQ(HESSI_P_ACQ_GAIN, 22);  // HESSI-7.1-P22
    EXPECT_EQ(HESSI_P_TIME_ACQ2PREC, 42);
    EXPECT_EQ(HESSI_P_A_LP_MAG, 43);
    EXPECT_EQ(HESSI_P_MAG_BIAS_Z, 48);
    EXPECT_EQ(HESSI_P_FSS_ALPHA0, 52);
    EXPECT_EQ(HESSI_P_FSS_BETA0, 53);
    EXPECT_EQ(HESSI_P_SPIN_CTRL_ECLIPSE_ONLY, 54);
    EXPECT_EQ(HESSI_P_TQR_I_MAX, 55);
}

// HESSI-7.1-R1: init copies the launch defaults and the default table passes the whole check.
TEST(HessiParams, DefaultsPassCheck_HESSI_7_1_R1)
{
    hessi_params_t p;
    std::memset(&p, 0xA5, sizeof(p));
    hessi_params_init(&p);
    for (const ExpectedRow &r : kRows) {
        EXPECT_DOUBLE_EQ(p.v[r.id], r.def) << r.name;
        // each default individually valid too (set to its own default is accepted)
        EXPECT_EQ(hessi_params_set(&p, static_cast<uint16_t>(r.id), r.def), HESSI_PARAM_OK) << r.name;
    }
    EXPECT_EQ(hessi_params_check(&p), HESSI_PARAM_OK);
}

// HESSI-7.1-R2: min and max accepted (inclusive), one ulp outside rejected with OUT_OF_RANGE and
// the table unchanged; for every parameter. The value is uploaded as float32 (PARAM_SET), so each
// end is the decimal limit or its float32 rounding, whichever lies further out (D-090): both are
// accepted, one double ulp beyond the outer one is not.
TEST(HessiParams, EveryParamBoundsInclusive_HESSI_7_1_R2)
{
    const double inf = std::numeric_limits<double>::infinity();
    for (const ExpectedRow &r : kRows) {
        SCOPED_TRACE(r.name);
        const uint16_t id = static_cast<uint16_t>(r.id);
        // through a volatile float: GCC 12 at -O2 folded static_cast<double>(static_cast<float>(x)) of these
        // constant rows back to x (no cvtsd2ss in the object), which would make lo32 == min, hi32 == max
        volatile float f_lo = static_cast<float>(r.min);
        volatile float f_hi = static_cast<float>(r.max);
        const double lo32 = f_lo;
        const double hi32 = f_hi;
        const double lo = std::min(r.min, lo32);
        const double hi = std::max(r.max, hi32);
        for (double v : {r.min, r.max, lo32, hi32}) {
            hessi_params_t p;
            hessi_params_init(&p);
            MakeRoomFor(&p, r.id, v);
            ASSERT_EQ(hessi_params_check(&p), HESSI_PARAM_OK);
            EXPECT_EQ(hessi_params_set(&p, id, v), HESSI_PARAM_OK);
            EXPECT_DOUBLE_EQ(p.v[r.id], v);
            EXPECT_EQ(hessi_params_check(&p), HESSI_PARAM_OK);
        }
        const double outside[] = {std::nextafter(lo, -inf), std::nextafter(hi, inf),
                                  r.min - 1.0, r.max + 1.0};
        for (double v : outside) {
            hessi_params_t p;
            hessi_params_init(&p);
            const hessi_params_t before = p;
            EXPECT_EQ(hessi_params_set(&p, id, v), HESSI_PARAM_OUT_OF_RANGE) << v;
            EXPECT_TRUE(SameTable(p, before));
        }
    }
}

// HESSI-7.1-R2: non-finite values are rejected, table unchanged.
TEST(HessiParams, NonFiniteRejected_HESSI_7_1_R2)
{
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    for (const ExpectedRow &r : kRows) {
        for (double v : bad) {
            hessi_params_t p;
            hessi_params_init(&p);
            const hessi_params_t before = p;
            EXPECT_EQ(hessi_params_set(&p, static_cast<uint16_t>(r.id), v), HESSI_PARAM_NOT_FINITE) << r.name;
            EXPECT_TRUE(SameTable(p, before));
        }
    }
    hessi_params_t p;
    hessi_params_init(&p);
    p.v[HESSI_P_ACQ_GAIN] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(hessi_params_check(&p), HESSI_PARAM_NOT_FINITE);
}

// HESSI-7.1-R2, seed Table 7-1 "integer" type: non-integer MODE_COMMAND / checks rejected.
TEST(HessiParams, NonIntegerRejected_HESSI_7_1_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const hessi_params_t before = p;
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_MODE_COMMAND, 2.5), HESSI_PARAM_NOT_INTEGER);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_MODE_COMMAND, std::nextafter(3.0, 4.0)), HESSI_PARAM_NOT_INTEGER);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_POINT_CHECK, 0.5), HESSI_PARAM_NOT_INTEGER);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_SPIN_CHECK, 0.999), HESSI_PARAM_NOT_INTEGER);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_SPIN_CTRL_ECLIPSE_ONLY, 0.25), HESSI_PARAM_NOT_INTEGER);
    EXPECT_TRUE(SameTable(p, before));
    // all integral values in range accepted
    for (int m = 1; m <= 5; ++m) {
        EXPECT_EQ(hessi_params_set(&p, HESSI_P_MODE_COMMAND, static_cast<double>(m)), HESSI_PARAM_OK);
        EXPECT_DOUBLE_EQ(p.v[HESSI_P_MODE_COMMAND], m);
    }
    // a float parameter accepts a fraction
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_SAS_DELAY, 2.625), HESSI_PARAM_OK);
    hessi_params_t q;
    hessi_params_init(&q);
    q.v[HESSI_P_POINT_CHECK] = 0.5;
    EXPECT_EQ(hessi_params_check(&q), HESSI_PARAM_NOT_INTEGER);
}

// HESSI-7.1-R1 (consistency, HESSI-6.4.1-R3 / HESSI-6.4.2-R1 hysteresis pairs).
TEST(HessiParams, InconsistentHysteresisRejected_HESSI_7_1_R1)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const hessi_params_t before = p;
    // POINT_LOW 0.0018 is in range (0..0.002) but > POINT_HIGH 0.001745
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_POINT_LOW, 0.0018), HESSI_PARAM_INCONSISTENT);
    // POINT_HIGH 0.0008 is in range but < POINT_LOW 0.0008725
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_POINT_HIGH, 0.0008), HESSI_PARAM_INCONSISTENT);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_DELTA_SPIN_LOW, 0.15), HESSI_PARAM_INCONSISTENT);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_DELTA_SPIN_HIGH, 0.04), HESSI_PARAM_INCONSISTENT);
    EXPECT_TRUE(SameTable(p, before));
    // equality is consistent
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_POINT_LOW, 0.001745), HESSI_PARAM_OK);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_DELTA_SPIN_LOW, 0.1), HESSI_PARAM_OK);
    // whole-table check
    hessi_params_t q;
    hessi_params_init(&q);
    q.v[HESSI_P_POINT_LOW] = 0.002;
    q.v[HESSI_P_POINT_HIGH] = 0.001;
    EXPECT_EQ(hessi_params_check(&q), HESSI_PARAM_INCONSISTENT);
    hessi_params_init(&q);
    q.v[HESSI_P_DELTA_SPIN_LOW] = 0.2;
    EXPECT_EQ(hessi_params_check(&q), HESSI_PARAM_INCONSISTENT);
}

// HESSI-7.1-R2: unknown ids (0 and > 55) rejected, nothing changes.
TEST(HessiParams, UnknownIdRejected_HESSI_7_1_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const hessi_params_t before = p;
    EXPECT_EQ(hessi_params_set(&p, 0, 1.0), HESSI_PARAM_UNKNOWN_ID);
    EXPECT_EQ(hessi_params_set(&p, 59, 1.0), HESSI_PARAM_UNKNOWN_ID);
    EXPECT_EQ(hessi_params_set(&p, 0xFFFF, 1.0), HESSI_PARAM_UNKNOWN_ID);
    EXPECT_TRUE(SameTable(p, before));
    EXPECT_EQ(hessi_params_set(nullptr, 1, 1.0), HESSI_PARAM_UNKNOWN_ID);
}

// HESSI-7.1-R1: whole-table uplink is all-or-nothing.
TEST(HessiParams, WholeTableLoadAllOrNothing_HESSI_7_1_R1)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_params_t cand = p;
    cand.v[HESSI_P_ACQ_GAIN] = 5.0e10;
    cand.v[HESSI_P_TIME_ACQ2PREC] = 10000.0;
    cand.v[HESSI_P_TQR_COMP23] = -3.5;
    const hessi_params_t good = cand;

    // one bad entry anywhere -> nothing changes, with the matching status
    struct Bad {
        int id;
        double v;
        hessi_param_status_t st;
    };
    const Bad bads[] = {
        {HESSI_P_TQR_SAT_HIGH, 100.5, HESSI_PARAM_OUT_OF_RANGE},
        {HESSI_P_TQR_I_MAX, 0.3, HESSI_PARAM_OUT_OF_RANGE},
        {HESSI_P_MODE_COMMAND, 1.5, HESSI_PARAM_NOT_INTEGER},
        {HESSI_P_SF_CSS, std::numeric_limits<double>::quiet_NaN(), HESSI_PARAM_NOT_FINITE},
        {HESSI_P_POINT_LOW, 0.002, HESSI_PARAM_INCONSISTENT},
    };
    for (const Bad &b : bads) {
        hessi_params_t c = good;
        c.v[b.id] = b.v;
        const hessi_params_t before = p;
        EXPECT_EQ(hessi_params_load(&p, &c), b.st) << b.id;
        EXPECT_TRUE(SameTable(p, before)) << b.id;
    }
    // a good table is copied
    EXPECT_EQ(hessi_params_load(&p, &good), HESSI_PARAM_OK);
    EXPECT_DOUBLE_EQ(p.v[HESSI_P_ACQ_GAIN], 5.0e10);
    EXPECT_DOUBLE_EQ(p.v[HESSI_P_TIME_ACQ2PREC], 10000.0);
    EXPECT_DOUBLE_EQ(p.v[HESSI_P_TQR_COMP23], -3.5);
    EXPECT_EQ(hessi_params_load(&p, nullptr), HESSI_PARAM_UNKNOWN_ID);
}
