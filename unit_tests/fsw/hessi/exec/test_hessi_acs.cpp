// test_hessi_acs.cpp - the HESSI ACS flight node (fsw/hessi/exec/hessi_acs*) on the bus: lockstep, bad input, commands.
// DESIGN.md sec 4 and 7 (bad input is normal input), HESSI spec Table 6-1, 7-1, 7-2, 7-3.
// Frames are built and read with the generated ICD code; expected values come from the spec
// (ranges, defaults, mode numbers) and from counting what the test itself sent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include "hessi_acs.h"
#include "hessi_acs_priv.h"  // the output schedule (hessi_acs_tlm_schedule_check)
#include "hessi_icd.h"
}

namespace {

struct Node {
    std::unique_ptr<hessi_acs_t> acs{new hessi_acs_t};
    Node() { hessi_acs_init(acs.get()); }
    std::vector<fsw_can_frame_t> rx(const fsw_can_frame_t& f) {
        hessi_acs_rx(acs.get(), &f);
        std::vector<fsw_can_frame_t> out;
        fsw_can_frame_t o;
        while (hessi_acs_tx_pop(acs.get(), &o) == 1) out.push_back(o);
        return out;
    }
};

fsw_can_frame_t frame(uint32_t id, const uint8_t* d, int len) {
    fsw_can_frame_t f{};
    f.id = id;
    f.dlc = uint8_t(len);
    std::memcpy(f.data, d, size_t(len));
    return f;
}

fsw_can_frame_t step(uint32_t k) {
    hessi_icd_step_t m{};
    m.step_tick = k;
    uint8_t b[8];
    return frame(HESSI_ICD_STEP_FRAME_ID, b, hessi_icd_step_pack(b, &m, 8));
}

fsw_can_frame_t sc_time(uint32_t ticks) {
    hessi_icd_sc_time_t m{};
    m.sc_time = ticks;
    uint8_t b[8];
    return frame(HESSI_ICD_SC_TIME_FRAME_ID, b, hessi_icd_sc_time_pack(b, &m, 8));
}

fsw_can_frame_t mag(int16_t x, int16_t y, int16_t z) {
    hessi_icd_mag_t m{};
    m.mag1 = x;
    m.mag2 = y;
    m.mag3 = z;
    uint8_t b[8];
    return frame(HESSI_ICD_MAG_FRAME_ID, b, hessi_icd_mag_pack(b, &m, 8));
}

fsw_can_frame_t param(uint16_t id, float v, uint8_t seq, uint8_t flags = 0) {
    hessi_icd_param_set_t m{};
    m.param_id = id;
    m.param_value = v;
    m.cmd_seq = seq;
    m.cmd_flags = flags;
    uint8_t b[8];
    return frame(HESSI_ICD_PARAM_SET_FRAME_ID, b, hessi_icd_param_set_pack(b, &m, 8));
}

// The Sun-sensor frames of one tick (eclipse: no light on any sensor, FSS_SPI 0).
void dark_sun_sensors(Node& n) {
    uint8_t b[8];
    hessi_icd_css_a_t ca{};
    n.rx(frame(HESSI_ICD_CSS_A_FRAME_ID, b, hessi_icd_css_a_pack(b, &ca, 8)));
    hessi_icd_css_b_t cb{};
    n.rx(frame(HESSI_ICD_CSS_B_FRAME_ID, b, hessi_icd_css_b_pack(b, &cb, 8)));
    hessi_icd_fss_ana_t fa{};
    n.rx(frame(HESSI_ICD_FSS_ANA_FRAME_ID, b, hessi_icd_fss_ana_pack(b, &fa, 8)));
    hessi_icd_fss_dig_t fd{};
    n.rx(frame(HESSI_ICD_FSS_DIG_FRAME_ID, b, hessi_icd_fss_dig_pack(b, &fd, 8)));
}

// One nominal tick: SC_TIME, MAG, the Sun sensors, STEP; returns the node's answer.
std::vector<fsw_can_frame_t> tick(Node& n, uint32_t k) {
    n.rx(sc_time(k));
    n.rx(mag(6000, -3000, 1500));  // ~ (22, -11, 5.5) uT
    dark_sun_sensors(n);
    return n.rx(step(k));
}

const fsw_can_frame_t* find(const std::vector<fsw_can_frame_t>& v, uint32_t id) {
    for (auto& f : v)
        if (f.id == id) return &f;
    return nullptr;
}

std::vector<hessi_icd_cmd_ack_t> acks(const std::vector<fsw_can_frame_t>& v) {
    std::vector<hessi_icd_cmd_ack_t> out;
    for (auto& f : v)
        if (f.id == HESSI_ICD_CMD_ACK_FRAME_ID) {
            hessi_icd_cmd_ack_t a{};
            hessi_icd_cmd_ack_unpack(&a, f.data, f.dlc);
            out.push_back(a);
        }
    return out;
}

uint32_t done_tick(const std::vector<fsw_can_frame_t>& v) {
    EXPECT_FALSE(v.empty());
    const auto& last = v.back();
    EXPECT_EQ(last.id, HESSI_ICD_DONE_ACS_FRAME_ID) << "DONE must be the last frame of a tick";
    hessi_icd_done_acs_t d{};
    hessi_icd_done_acs_unpack(&d, last.data, last.dlc);
    return d.done_tick;
}

// Deterministic generator for junk (xorshift64*), independent of the code under test.
struct Junk {
    uint64_t s = 0x9E3779B97F4A7C15ull;
    uint64_t next() {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        return s * 2685821657736338717ull;
    }
};

// The ICD's frame ids and lengths, read from the DBC text itself (BO_ lines).
std::map<uint32_t, int> dbc_frames() {
    std::ifstream in(PIL_SOURCE_DIR "/fsw/icd/hessi.dbc");
    std::map<uint32_t, int> m;
    std::string line;
    const std::regex bo(R"(^BO_ (\d+) \w+: (\d+) )");
    std::smatch sm;
    while (std::getline(in, line))
        if (std::regex_search(line, sm, bo)) m[uint32_t(std::stoul(sm[1]))] = std::stoi(sm[2]);
    return m;
}

}  // namespace

// HESSI-5.1-R1, HESSI-7.2-R2 (T-09): power-on in Acquisition (MODE_COMMAND default 1), defaults loaded.
TEST(HessiNode, PowerOnIsAcquisitionWithDefaults_HESSI_5_1_R1) {
    Node n;
    EXPECT_EQ(n.acs->ctrl.mode, 1);
    EXPECT_EQ(n.acs->params.v[HESSI_P_ACQ_GAIN], 1.0e11);      // Table 7-1 row 22
    EXPECT_EQ(n.acs->params.v[HESSI_P_TIME_ACQ2PREC], 9000.0);  // Table 7-1 row 42
    EXPECT_EQ(n.acs->ctrl.ground_mode, 0);
}

// DESIGN.md sec 4: STEP(k) -> tick-k outputs, DONE(k) last; TQR_CMD present; mode echoed.
TEST(HessiNode, StepAnswersOutputsThenDone) {
    Node n;
    auto out = tick(n, 0);
    EXPECT_EQ(done_tick(out), 0u);
    const auto* t = find(out, HESSI_ICD_TQR_CMD_FRAME_ID);
    ASSERT_NE(t, nullptr);
    hessi_icd_tqr_cmd_t m{};
    hessi_icd_tqr_cmd_unpack(&m, t->data, t->dlc);
    EXPECT_EQ(m.tqr_mode, 1);
    ASSERT_NE(find(out, HESSI_ICD_TLM_A_FRAME_ID), nullptr);
    ASSERT_NE(find(out, HESSI_ICD_TLM_ERR1_FRAME_ID), nullptr);  // tick 0 is a housekeeping tick
    out = tick(n, 1);
    EXPECT_EQ(done_tick(out), 1u);
    EXPECT_EQ(find(out, HESSI_ICD_TLM_ERR1_FRAME_ID), nullptr);  // 1 Hz housekeeping only
}

// Issue 12 (rates as a table): every row of the output schedule is valid, and over two seconds each
// tick queues exactly the frames of its rates in the fixed order: the actuator command, the 8 Hz
// telemetry, TLM_TAU at 1 Hz half a second after the whole second, housekeeping (STATUS, ERR1, ERR2)
// at 1 Hz on the whole second, DONE last. Expected order written from the ICD rates (hessi.dbc).
TEST(HessiNode, OutputScheduleRatesAndOrder) {
    EXPECT_EQ(hessi_acs_tlm_schedule_check(), 0u);
    Node n;
    for (uint32_t k = 0; k < 16; ++k) {
        const auto out = tick(n, k);
        std::vector<uint32_t> want = {HESSI_ICD_TQR_CMD_FRAME_ID, HESSI_ICD_TLM_A_FRAME_ID, HESSI_ICD_TLM_MAG_FRAME_ID,
                                      HESSI_ICD_TLM_CSS_FRAME_ID, HESSI_ICD_TLM_FSS_FRAME_ID, HESSI_ICD_TLM_SAS_FRAME_ID,
                                      HESSI_ICD_TLM_CTRL_FRAME_ID};
        if (k % 8 == 4) want.push_back(HESSI_ICD_TLM_TAU_FRAME_ID);
        for (uint32_t id : {HESSI_ICD_TLM_SPIN_FRAME_ID, HESSI_ICD_TLM_DIPOLE_FRAME_ID, HESSI_ICD_TLM_PARAM_FRAME_ID})
            want.push_back(id);
        if (k % 8 == 0)
            for (uint32_t id : {HESSI_ICD_TLM_STATUS_FRAME_ID, HESSI_ICD_TLM_ERR1_FRAME_ID, HESSI_ICD_TLM_ERR2_FRAME_ID})
                want.push_back(id);
        want.push_back(HESSI_ICD_DONE_ACS_FRAME_ID);
        std::vector<uint32_t> got;
        for (const auto& f : out) got.push_back(f.id);
        EXPECT_EQ(got, want) << "tick " << k;
    }
}

// HESSI-4.1.1-R3 / P-13: with a constant field and zero rates the B-dot law outputs ~0, and the
// currents always respect +/-0.25 A (HESSI-7.2-R4).
TEST(HessiNode, CurrentsWithinLimitEveryTick_HESSI_7_2_R4) {
    Node n;
    for (uint32_t k = 0; k < 200; ++k) {
        n.rx(sc_time(k));
        // a field rotating in the body at 0.2 rad/s (tumbling), so the law is active
        const double a = 0.2 * 0.125 * k;
        n.rx(mag(int16_t(8000 * std::cos(a)), int16_t(8000 * std::sin(a)), 3000));
        dark_sun_sensors(n);
        auto out = n.rx(step(k));
        const auto* t = find(out, HESSI_ICD_TQR_CMD_FRAME_ID);
        ASSERT_NE(t, nullptr);
        hessi_icd_tqr_cmd_t m{};
        hessi_icd_tqr_cmd_unpack(&m, t->data, t->dlc);
        for (int16_t c : {m.ix, m.iy, m.iz}) EXPECT_LE(std::abs(int(c)), 32767);  // 32767 counts = 0.25 A
    }
    EXPECT_GT(std::fabs(n.acs->m_cmd[0]) + std::fabs(n.acs->m_cmd[1]), 1.0);  // the law did act
}

// DESIGN.md sec 7: unknown id, wrong DLC, out-of-range counts are counted; the node keeps answering.
TEST(HessiNode, BadFramesCountedAndSurvived) {
    Node n;
    tick(n, 0);
    uint8_t d[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    n.rx(frame(0x7FF, d, 8));                           // unknown id
    n.rx(frame(0x555, d, 3));                           // unknown id
    n.rx(frame(HESSI_ICD_MAG_FRAME_ID, d, 6));          // MAG is 8 bytes
    n.rx(frame(HESSI_ICD_SC_TIME_FRAME_ID, d, 8));      // SC_TIME is 5 bytes
    {
        hessi_icd_fss_dig_t m{};
        m.coarsex = 64;  // 6-bit Gray code: 0..63 (OCR-08)
        uint8_t b[8];
        n.rx(frame(HESSI_ICD_FSS_DIG_FRAME_ID, b, hessi_icd_fss_dig_pack(b, &m, 8)));
    }
    n.rx(sc_time(800000001u));  // 1e8 s + 1/8 s: beyond the Table 7-2 SC_time range
    EXPECT_EQ(n.acs->err.unknown_id, 2u);
    EXPECT_EQ(n.acs->err.bad_dlc, 2u);
    EXPECT_EQ(n.acs->err.out_of_range, 2u);
    EXPECT_EQ(n.acs->in.sc_time_ticks, 0u) << "an out-of-range SC_time must not be used";
    EXPECT_EQ(n.acs->in.coarse_gray[0], 0u);
    auto out = tick(n, 1);
    EXPECT_EQ(done_tick(out), 1u);
    // the counters are in telemetry at the next housekeeping tick (tick 8)
    for (uint32_t k = 2; k < 8; ++k) tick(n, k);
    out = tick(n, 8);
    const auto* e = find(out, HESSI_ICD_TLM_ERR1_FRAME_ID);
    ASSERT_NE(e, nullptr);
    hessi_icd_tlm_err1_t m{};
    hessi_icd_tlm_err1_unpack(&m, e->data, e->dlc);
    EXPECT_EQ(m.err_unknown_id, 2);
    EXPECT_EQ(m.err_bad_dlc, 2);
    EXPECT_EQ(m.err_out_of_range, 2);
}

// DESIGN.md sec 4: a repeated STEP is counted, answered with DONE, and does not run the cycle again;
// skipped ticks are counted.
TEST(HessiNode, StepRepeatAndSkipCounted) {
    Node n;
    tick(n, 0);
    tick(n, 1);
    auto out = n.rx(step(1));  // repeat
    EXPECT_EQ(n.acs->err.step_repeat, 1u);
    EXPECT_EQ(done_tick(out), 1u);
    EXPECT_EQ(find(out, HESSI_ICD_TQR_CMD_FRAME_ID), nullptr) << "repeated STEP must not re-run the cycle";
    out = n.rx(step(0));  // stale
    EXPECT_EQ(n.acs->err.step_repeat, 2u);
    out = tick(n, 5);  // ticks 2, 3, 4 skipped
    EXPECT_EQ(n.acs->err.step_skip, 3u);
    EXPECT_EQ(done_tick(out), 5u);
    EXPECT_NE(find(out, HESSI_ICD_TQR_CMD_FRAME_ID), nullptr);
}

// DESIGN.md sec 7: a sensor frame missing for a tick is counted and the previous value held.
TEST(HessiNode, MissingSensorCountedAndHeld) {
    Node n;
    tick(n, 0);
    const double bx = n.acs->mag.b[0];
    n.rx(sc_time(1));
    dark_sun_sensors(n);
    auto out = n.rx(step(1));  // no MAG this tick
    EXPECT_EQ(n.acs->err.sensor_missing, 1u);
    EXPECT_EQ(done_tick(out), 1u);
    EXPECT_DOUBLE_EQ(n.acs->mag.b[0], bx);  // same counts held -> same calibrated field
    out = n.rx(step(2));  // nothing: SC_TIME, MAG, CSS_A, CSS_B, FSS_ANA, FSS_DIG all missing
    EXPECT_EQ(n.acs->err.sensor_missing, 7u);
    EXPECT_EQ(n.acs->in.sc_time_ticks, 2u) << "missing SC_time is carried forward one tick per cycle";
}

// DESIGN.md sec 7: a burst of 10 000 junk frames is counted frame by frame; STEP still answered.
TEST(HessiNode, JunkBurstOf10000Survived) {
    Node n;
    tick(n, 0);
    const auto icd = dbc_frames();
    ASSERT_GT(icd.size(), 20u);
    Junk j;
    uint32_t want_unknown = 0, want_bad_dlc = 0, sent = 0;
    while (sent < 10000) {
        const uint32_t id = uint32_t(j.next() % 0x800);
        if (id == HESSI_ICD_STEP_FRAME_ID || id == HESSI_ICD_PARAM_SET_FRAME_ID || id == HESSI_ICD_PING_FRAME_ID)
            continue;  // lockstep and commands have their own tests
        const int dlc = int(j.next() % 9);
        uint8_t d[8];
        for (auto& b : d) b = uint8_t(j.next());
        const auto it = icd.find(id);
        if (it == icd.end())
            ++want_unknown;
        else if (it->second != dlc)
            ++want_bad_dlc;
        n.rx(frame(id, d, dlc));
        ++sent;
    }
    EXPECT_EQ(n.acs->err.unknown_id, want_unknown);
    EXPECT_EQ(n.acs->err.bad_dlc, want_bad_dlc);
    auto out = tick(n, 1);
    EXPECT_EQ(done_tick(out), 1u);
    for (uint32_t k = 2; k < 100; ++k) EXPECT_EQ(done_tick(tick(n, k)), k);
    for (double m : n.acs->m_cmd) EXPECT_TRUE(std::isfinite(m));
}

// HESSI-7.1-R1, HESSI-7.1-R2: a valid uplink is applied and acknowledged; an out-of-range one is
// rejected with the reason and changes nothing; a short frame is rejected BAD_LENGTH; unknown id.
TEST(HessiNode, ParameterUplinkAcceptedOrRejected_HESSI_7_1_R1) {
    Node n;
    tick(n, 0);
    n.rx(param(HESSI_P_ACQ_SPIN_COM, 0.05f, 1));
    n.rx(param(HESSI_P_ACQ_GAIN, 2e11f, 2));   // range 0..1e11
    n.rx(param(HESSI_P_MODE_COMMAND, 2.5f, 3));  // int
    n.rx(param(77, 1.0f, 4));                  // no such item
    uint8_t shortf[4] = {uint8_t(HESSI_P_SAS_DELAY), 0, 5, 0};
    n.rx(frame(HESSI_ICD_PARAM_SET_FRAME_ID, shortf, 4));
    n.rx(param(HESSI_P_SAS_DELAY, std::nanf(""), 6));
    auto a = acks(tick(n, 1));
    ASSERT_EQ(a.size(), 6u);
    EXPECT_EQ(a[0].ack_status, HESSI_ACK_ACCEPTED);
    EXPECT_FLOAT_EQ(a[0].ack_value, 0.05f);
    EXPECT_EQ(a[1].ack_status, HESSI_ACK_OUT_OF_RANGE);
    EXPECT_FLOAT_EQ(a[1].ack_value, 1e11f) << "ACK carries the value still in effect";
    EXPECT_EQ(a[2].ack_status, HESSI_ACK_NOT_INTEGER);
    EXPECT_EQ(a[3].ack_status, HESSI_ACK_UNKNOWN_ID);
    EXPECT_EQ(a[4].ack_status, HESSI_ACK_BAD_LENGTH);
    EXPECT_EQ(a[4].ack_seq, 5);
    EXPECT_EQ(a[5].ack_status, HESSI_ACK_NOT_FINITE);
    EXPECT_DOUBLE_EQ(n.acs->params.v[HESSI_P_ACQ_SPIN_COM], double(0.05f));
    EXPECT_EQ(n.acs->params.v[HESSI_P_ACQ_GAIN], 1e11);
    EXPECT_EQ(n.acs->params.v[HESSI_P_SAS_DELAY], 2.5);
    EXPECT_EQ(n.acs->ctrl.mode, 1);
    EXPECT_EQ(n.acs->err.cmd_accepted, 1u);
    EXPECT_EQ(n.acs->err.cmd_rejected, 5u);
}

// HESSI-7.1-R1: whole-table uplink (stage + commit) is validated whole; one bad entry rejects it all.
TEST(HessiNode, WholeTableLoadRejectedWhole_HESSI_7_1_R1) {
    Node n;
    tick(n, 0);
    n.rx(param(HESSI_P_TQR_SAT_HIGH, 50.f, 1, 1));
    n.rx(param(HESSI_P_POINT_LOW, 0.003f, 2, 1));  // range 0..0.002
    n.rx(param(HESSI_CMD_TABLE_COMMIT, 2.f, 3));
    auto a = acks(tick(n, 1));
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a[0].ack_status, HESSI_ACK_STAGED);
    EXPECT_EQ(a[2].ack_status, HESSI_ACK_OUT_OF_RANGE);
    EXPECT_EQ(n.acs->params.v[HESSI_P_TQR_SAT_HIGH], 60.0) << "nothing of a rejected table is applied";
    n.rx(param(HESSI_P_TQR_SAT_HIGH, 50.f, 4, 1));
    n.rx(param(HESSI_P_POINT_LOW, 0.001f, 5, 1));
    n.rx(param(HESSI_CMD_TABLE_COMMIT, 3.f, 6));  // wrong count
    a = acks(tick(n, 2));
    EXPECT_EQ(a.back().ack_status, HESSI_ACK_COUNT_MISMATCH);
    EXPECT_EQ(n.acs->params.v[HESSI_P_TQR_SAT_HIGH], 60.0);
    n.rx(param(HESSI_P_TQR_SAT_HIGH, 50.f, 7, 1));
    n.rx(param(HESSI_P_POINT_LOW, 0.001f, 8, 1));
    n.rx(param(HESSI_CMD_TABLE_COMMIT, 2.f, 9));
    a = acks(tick(n, 3));
    EXPECT_EQ(a.back().ack_status, HESSI_ACK_ACCEPTED);
    EXPECT_EQ(n.acs->params.v[HESSI_P_TQR_SAT_HIGH], 50.0);
    EXPECT_DOUBLE_EQ(n.acs->params.v[HESSI_P_POINT_LOW], double(0.001f));
}

// Seed Table 7-1 ranges as printed (rows 1..42, HESSI-7.1-P01..P42), the digest H Sec 3 additions
// (43..55) and the deviation parameters 56 (D-041) and 57 (D-042), as decimal text: the ground encodes the
// text, not a double.
struct RangeText {
    int id;
    const char* lo;
    const char* hi;
};
const RangeText kTable71Ranges[] = {
    {1, "1", "5"},          {2, "0", "0.001"},      {3, "-1", "1"},          {4, "-1", "1"},
    {5, "-0.0001", "0.0001"}, {6, "-0.0001", "0.0001"}, {7, "0", "5.0"},     {8, "-20", "20"},
    {9, "-20", "20"},       {10, "-20", "20"},      {11, "-20", "20"},       {12, "-20", "20"},
    {13, "-20", "20"},      {14, "-20", "20"},      {15, "-20", "20"},       {16, "-20", "20"},
    {17, "0", "100"},       {18, "0", "100"},       {19, "0", "100"},        {20, "0", "0.1"},
    {21, "0", "2"},         {22, "0", "1.0e+11"},   {23, "0", "1.0e+06"},    {24, "0", "5"},
    {25, "0", "20"},        {26, "0", "10"},        {27, "0", "0.004"},      {28, "0", "0.002"},
    {29, "0", "1"},         {30, "0", "0.4"},       {31, "0", "0.2"},        {32, "0", "1"},
    {33, "0", "0.2"},       {34, "0", "0.01"},      {35, "0", "0.01"},       {36, "0", "0.01"},
    {37, "0", "0.1"},       {38, "0", "0.5"},       {39, "0", "0.5"},        {40, "0", "0.5"},
    {41, "0", "1800"},      {42, "0", "11000"},
    // digest H Sec 3 additions
    {43, "0", "25"},        {44, "0", "10"},        {45, "0", "50"},         {46, "0.5e-3", "2e-3"},
    {47, "0", "0.01"},      {48, "-1e-4", "1e-4"},  {49, "0", "0.2"},        {50, "0", "5e-6"},
    {51, "0", "2e-5"},      {52, "-0.01", "0.01"},  {53, "-0.01", "0.01"},   {54, "0", "1"},
    {55, "0", "0.25"},      {56, "0", "2.0"},           {57, "0", "0.1745"},    {58, "0", "60"},
};

// The consistency partner that must move first for `id` = `v` to be consistent (seed Sec 6.4.1/6.4.2
// hysteresis pairs, POINT_LOW <= POINT_HIGH, DELTA_SPIN_LOW <= DELTA_SPIN_HIGH): the partner's own
// Table 7-1 end (0.004, 0.4 at the top; 0 at the bottom). Returns false if none is needed.
bool partner_for(int id, bool at_max, uint16_t* pid, const char** pval) {
    if (id == HESSI_P_POINT_LOW && at_max) { *pid = HESSI_P_POINT_HIGH; *pval = "0.004"; return true; }
    if (id == HESSI_P_POINT_HIGH && !at_max) { *pid = HESSI_P_POINT_LOW; *pval = "0"; return true; }
    if (id == HESSI_P_DELTA_SPIN_LOW && at_max) { *pid = HESSI_P_DELTA_SPIN_HIGH; *pval = "0.4"; return true; }
    if (id == HESSI_P_DELTA_SPIN_HIGH && !at_max) { *pid = HESSI_P_DELTA_SPIN_LOW; *pval = "0"; return true; }
    return false;
}

// HESSI-7.1-R1, HESSI-7.1-R2 (rows HESSI-7.1-P01..P42, the Sec 3 additions and 56, 57), D-090: each range's both
// ends over the bus. The ground encodes the printed decimal limit as float32 (strtof, round to nearest);
// the node answers ACCEPTED and puts that float32 in effect; the next float32 beyond the end is
// OUT_OF_RANGE and changes nothing. Eight maxima (0.001, 0.1 twice, 0.004, 0.002, 0.4, 0.2 twice) have a
// float32 above the decimal limit and were rejected before D-090.
TEST(HessiNode, EveryTable71RangeBothEndsOverTheBus_HESSI_7_1_R2) {
    int widened = 0;
    for (const RangeText& r : kTable71Ranges) {
        for (int end = 0; end < 2; ++end) {
            const bool at_max = (end == 1);
            const char* text = at_max ? r.hi : r.lo;
            const float f = std::strtof(text, nullptr);
            const float beyond = std::nextafter(f, at_max ? INFINITY : -INFINITY);
            SCOPED_TRACE(std::string("param ") + std::to_string(r.id) + (at_max ? " max " : " min ") + text);
            if (r.id <= 42 && at_max && double(f) > std::strtod(text, nullptr)) ++widened;
            for (int k = 0; k < 2; ++k) {
                Node n;
                tick(n, 0);
                uint16_t pid = 0;
                const char* pval = nullptr;
                uint8_t seq = 1;
                const bool partner = partner_for(r.id, at_max, &pid, &pval);
                if (partner) n.rx(param(pid, std::strtof(pval, nullptr), seq++));
                const double before = n.acs->params.v[r.id];
                n.rx(param(uint16_t(r.id), k == 0 ? f : beyond, seq));
                const auto a = acks(tick(n, 1));
                ASSERT_EQ(a.size(), partner ? 2u : 1u);
                if (partner) {
                    EXPECT_EQ(a.front().ack_status, HESSI_ACK_ACCEPTED) << "partner " << pid;
                }
                const auto& last = a.back();
                EXPECT_EQ(last.ack_param_id, r.id);
                if (k == 0) {
                    EXPECT_EQ(last.ack_status, HESSI_ACK_ACCEPTED) << "the float32 of the printed limit";
                    EXPECT_EQ(n.acs->params.v[r.id], double(f));
                    EXPECT_EQ(last.ack_value, f);
                } else {
                    EXPECT_EQ(last.ack_status, HESSI_ACK_OUT_OF_RANGE) << "the next float32 beyond: " << beyond;
                    EXPECT_EQ(n.acs->params.v[r.id], before);
                }
            }
        }
    }
    EXPECT_EQ(widened, 8) << "Table 7-1 maxima whose float32 lies above the printed limit (counted beforehand with numpy.float32, D-090)";
}

// Seed Table 6-1, transcribed: may the ground take the mode from row `from` to column `to`? Mode
// numbers P-01 (1 Acq, 2 Prec, 3 Spin, 4 Normal, 5 Idle). "Ground Command" cells: the whole Idle column
// and the whole Idle row. Cells with only an autonomous condition (Acq->Prec, Acq->Normal, Prec->Normal,
// Spin->Normal) or "None" are not ground paths; sec 5.3 in particular: Spin only from Idle. The blank
// diagonal is "no transition": commanding the current mode is accepted and changes nothing (as
// GROUND_MODE's hold, D-037).
//                              to:  Acq    Prec   Spin   Normal Idle
const bool kTable61Ground[5][5] = {{true,  false, false, false, true},   // from Acq
                                   {false, true,  false, false, true},   // from Prec
                                   {false, false, true,  false, true},   // from Spin
                                   {false, false, false, true,  true},   // from Normal
                                   {true,  true,  true,  true,  true}};  // from Idle

// HESSI-6.6-R8, HESSI-5.3-R1, HESSI-7.2-R2 (D-091): MODE_COMMAND over the bus, every cell of Table 6-1.
// The node is put in `from` by the ground paths GROUND_MODE 5, GROUND_MODE from, GROUND_MODE 0 (release);
// the next tick's MODE_COMMAND = to is ACCEPTED and enters `to` with the entry actions (one transition,
// time in mode restarted: one cycle = 0.125 s after the tick) where Table 6-1 has a ground path, and is
// NOT_ALLOWED, changing neither the mode nor the parameter, where it has none.
TEST(HessiNode, ModeCommandObeysTable61_HESSI_6_6_R8) {
    for (int from = 1; from <= 5; ++from) {
        for (int to = 1; to <= 5; ++to) {
            SCOPED_TRACE("MODE_COMMAND from " + std::to_string(from) + " to " + std::to_string(to));
            Node n;
            tick(n, 0);
            n.rx(param(HESSI_CMD_GROUND_MODE, 5.f, 1));
            n.rx(param(HESSI_CMD_GROUND_MODE, float(from), 2));
            n.rx(param(HESSI_CMD_GROUND_MODE, 0.f, 3));
            auto a = acks(tick(n, 1));
            ASSERT_EQ(a.size(), 3u);
            for (const auto& x : a) ASSERT_EQ(x.ack_status, HESSI_ACK_ACCEPTED);
            ASSERT_EQ(n.acs->ctrl.mode, from);
            ASSERT_EQ(n.acs->ctrl.ground_mode, 0u);
            const uint32_t transitions = n.acs->ctrl.n_transitions;
            const double mc_before = n.acs->params.v[HESSI_P_MODE_COMMAND];
            const double t_before = n.acs->ctrl.t_in_mode;
            n.rx(param(HESSI_P_MODE_COMMAND, float(to), 4));
            a = acks(tick(n, 2));
            ASSERT_EQ(a.size(), 1u);
            const bool allowed = kTable61Ground[from - 1][to - 1];
            if (!allowed) {
                EXPECT_EQ(a[0].ack_status, HESSI_ACK_NOT_ALLOWED);
                EXPECT_EQ(n.acs->ctrl.mode, from);
                EXPECT_EQ(n.acs->params.v[HESSI_P_MODE_COMMAND], mc_before);
                EXPECT_EQ(a[0].ack_value, float(mc_before)) << "ACK carries the value still in effect";
                EXPECT_EQ(n.acs->ctrl.n_transitions, transitions);
                EXPECT_EQ(n.acs->ctrl.t_in_mode, t_before + 0.125);
            } else {
                EXPECT_EQ(a[0].ack_status, HESSI_ACK_ACCEPTED);
                EXPECT_EQ(n.acs->ctrl.mode, to);
                EXPECT_EQ(n.acs->params.v[HESSI_P_MODE_COMMAND], double(to));
                EXPECT_EQ(n.acs->ctrl.ground_mode, 0u) << "MODE_COMMAND does not hold the mode (sec 7.2)";
                EXPECT_EQ(n.acs->ctrl.n_transitions, transitions + (to != from ? 1u : 0u));
                EXPECT_EQ(n.acs->ctrl.t_in_mode, to != from ? 0.125 : t_before + 0.125);
                EXPECT_EQ(n.acs->ctrl.to_idle_flag, 0u);
            }
        }
    }
}

// HESSI-7.2-R2 (D-091): while GROUND_MODE holds a mode, MODE_COMMAND is NOT_ALLOWED even on a Table 6-1
// path ("ground_mode holds the mode until it is reset to zero"); a staged whole table that changes
// MODE_COMMAND obeys Table 6-1 too: off a ground path the whole load is NOT_ALLOWED and nothing is applied.
TEST(HessiNode, ModeCommandHoldAndWholeTable_HESSI_7_2_R2) {
    Node n;
    tick(n, 0);
    n.rx(param(HESSI_CMD_GROUND_MODE, 1.f, 1));   // hold Acquisition
    n.rx(param(HESSI_P_MODE_COMMAND, 5.f, 2));    // Acq -> Idle is a ground path, but the hold wins
    auto a = acks(tick(n, 1));
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].ack_status, HESSI_ACK_ACCEPTED);
    EXPECT_EQ(a[1].ack_status, HESSI_ACK_NOT_ALLOWED);
    EXPECT_EQ(n.acs->ctrl.mode, 1);
    EXPECT_EQ(n.acs->params.v[HESSI_P_MODE_COMMAND], 1.0);
    n.rx(param(HESSI_CMD_GROUND_MODE, 0.f, 3));
    // whole table: TQR_SAT_HIGH 50 and MODE_COMMAND 3 (Acq -> Spin: "None" in Table 6-1)
    n.rx(param(HESSI_P_TQR_SAT_HIGH, 50.f, 4, 1));
    n.rx(param(HESSI_P_MODE_COMMAND, 3.f, 5, 1));
    n.rx(param(HESSI_CMD_TABLE_COMMIT, 2.f, 6));
    a = acks(tick(n, 2));
    ASSERT_EQ(a.size(), 4u);
    EXPECT_EQ(a[3].ack_status, HESSI_ACK_NOT_ALLOWED);
    EXPECT_EQ(n.acs->ctrl.mode, 1);
    EXPECT_EQ(n.acs->params.v[HESSI_P_TQR_SAT_HIGH], 60.0) << "nothing of a rejected table is applied";
    // the same table with MODE_COMMAND 5 (Acq -> Idle: ground path) is loaded and enters Idle
    n.rx(param(HESSI_P_TQR_SAT_HIGH, 50.f, 7, 1));
    n.rx(param(HESSI_P_MODE_COMMAND, 5.f, 8, 1));
    n.rx(param(HESSI_CMD_TABLE_COMMIT, 2.f, 9));
    a = acks(tick(n, 3));
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a[2].ack_status, HESSI_ACK_ACCEPTED);
    EXPECT_EQ(n.acs->ctrl.mode, 5);
    EXPECT_EQ(n.acs->params.v[HESSI_P_TQR_SAT_HIGH], 50.0);
    EXPECT_EQ(n.acs->params.v[HESSI_P_MODE_COMMAND], 5.0);
}

// HESSI-7.3-R1, HESSI-7.3-R2, HESSI-4.1.1-R6 (seed sec 7.3, D-092): the MAG temperature and the FSS state of
// health, as processed (input counts x 5/65536 V), are telemetered in the spare bits of TLM_MAG (byte 6, 0.02 V
// per count) and TLM_FSS (byte 6 bits 1-7, 0.04 V per count). Decoded here by hand from the frame bytes, not
// with the generated unpack. Hand arithmetic:
//   MAG_TEMP 13107 counts = 13107 * 5 / 65536 = 0.999985 V -> 0.999985 / 0.02 = 49.9992 -> 50
//   MAG_TEMP 32768 counts = 2.5 V (sec 7.3 nominal) -> 125
//   MAG_TEMP 65535 counts = 4.999924 V -> 249.996 -> 250 (5.00 V; the field's 255 is never reached)
//   FSS_SOH  45875 counts = 45875 * 5 / 65536 = 3.499985 V (sec 7.3 nominal 3.5 V) -> 87.4996 -> 87
//   FSS_SOH  26214 counts = 1.999969 V -> 49.9992 -> 50
//   FSS_SOH  65535 counts = 4.999924 V -> 124.998 -> 125 (5.00 V; the 7-bit field's 127 is never reached)
TEST(HessiNode, MagTemperatureAndFssHealthInTelemetry_HESSI_7_3_R2) {
    struct Case {
        uint16_t mag_temp, fss_soh;
        unsigned mag_temp_tlm, fss_soh_tlm;
    };
    const Case cases[] = {{13107, 45875, 50, 87}, {32768, 26214, 125, 50}, {65535, 65535, 250, 125}};
    Node n;
    uint32_t k = 0;
    for (const Case& c : cases) {
        n.rx(sc_time(k));
        uint8_t b[8] = {0};
        // MAG: MAG1..3 = 0, MAG_TEMP in bytes 6-7, little-endian (hessi.dbc 48|16@1+)
        b[6] = uint8_t(c.mag_temp & 0xFF);
        b[7] = uint8_t(c.mag_temp >> 8);
        n.rx(frame(HESSI_ICD_MAG_FRAME_ID, b, 8));
        dark_sun_sensors(n);
        // FSS_DIG: coarse 0, 0, SPI 0, seq 0, FSS_SOH in bytes 4-5 (32|16@1+), 6 bytes
        uint8_t d[8] = {0, 0, 0, 0, uint8_t(c.fss_soh & 0xFF), uint8_t(c.fss_soh >> 8), 0, 0};
        n.rx(frame(HESSI_ICD_FSS_DIG_FRAME_ID, d, 6));
        const auto out = n.rx(step(k++));
        const auto* tm = find(out, HESSI_ICD_TLM_MAG_FRAME_ID);
        const auto* tf = find(out, HESSI_ICD_TLM_FSS_FRAME_ID);
        ASSERT_NE(tm, nullptr);
        ASSERT_NE(tf, nullptr);
        EXPECT_EQ(n.acs->err.bad_dlc, 0u) << "FSS_DIG is 6 bytes";
        EXPECT_EQ(unsigned(tm->data[6]), c.mag_temp_tlm) << c.mag_temp;
        EXPECT_EQ(unsigned(tf->data[6] >> 1), c.fss_soh_tlm) << c.fss_soh;
        EXPECT_EQ(tf->data[6] & 1u, 0u) << "bit 0 stays FSS_SPI (0 here)";
        EXPECT_NEAR((tm->data[6]) * 0.02, c.mag_temp * 5.0 / 65536.0, 0.01) << "within half a telemetry LSB";
        EXPECT_NEAR((tf->data[6] >> 1) * 0.04, c.fss_soh * 5.0 / 65536.0, 0.02);
    }
}

// DESIGN.md sec 7: more commands in one tick than the queue holds are counted, not crashed on.
TEST(HessiNode, CommandFloodCounted) {
    Node n;
    tick(n, 0);
    for (int i = 0; i < 20; ++i) n.rx(param(HESSI_P_SAS_DELAY, 1.0f, uint8_t(i)));
    EXPECT_EQ(n.acs->err.rx_overflow, 20u - HESSI_CMDQ_LEN);
    auto a = acks(tick(n, 1));
    EXPECT_EQ(a.size(), size_t(HESSI_CMDQ_LEN));
}

// HESSI-6.6-R1: Acq -> Prec when the time in Acquisition reaches TIME_ACQ2PREC (here uplinked to 10 s:
// the transition is on the tick at t = 10.0 s, k = 80, not before).
TEST(HessiNode, AcqToPrecOnTime_HESSI_6_6_R1) {
    Node n;
    n.rx(param(HESSI_P_TIME_ACQ2PREC, 10.f, 1));
    for (uint32_t k = 0; k < 80; ++k) {
        tick(n, k);
        ASSERT_EQ(n.acs->ctrl.mode, 1) << "tick " << k;
    }
    tick(n, 80);
    EXPECT_EQ(n.acs->ctrl.mode, 2);
}

// HESSI-6.5-R1, HESSI-7.2-R2: ground_mode = Idle holds Idle with exactly zero currents; ground_mode
// out of range is rejected.
TEST(HessiNode, GroundModeIdleZeroCurrents_HESSI_6_5_R1) {
    Node n;
    for (uint32_t k = 0; k < 40; ++k) {
        n.rx(sc_time(k));
        const double a = 0.3 * 0.125 * k;
        n.rx(mag(int16_t(8000 * std::cos(a)), int16_t(8000 * std::sin(a)), 3000));
        dark_sun_sensors(n);
        n.rx(step(k));
    }
    n.rx(param(HESSI_CMD_GROUND_MODE, 5.f, 1));
    n.rx(param(HESSI_CMD_GROUND_MODE, 6.f, 2));
    n.rx(sc_time(40));
    n.rx(mag(100, 8000, 3000));
    dark_sun_sensors(n);
    auto out = n.rx(step(40));
    auto a = acks(out);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].ack_status, HESSI_ACK_ACCEPTED);
    EXPECT_EQ(a[1].ack_status, HESSI_ACK_OUT_OF_RANGE);
    const auto* t = find(out, HESSI_ICD_TQR_CMD_FRAME_ID);
    ASSERT_NE(t, nullptr);
    hessi_icd_tqr_cmd_t m{};
    hessi_icd_tqr_cmd_unpack(&m, t->data, t->dlc);
    EXPECT_EQ(m.ix, 0);
    EXPECT_EQ(m.iy, 0);
    EXPECT_EQ(m.iz, 0);
    EXPECT_EQ(m.tqr_mode, 5);
}

// HESSI-7.1-R2: the DBC's command dictionary (PARAM_ID value table) names exactly the flight table's
// parameters, id for id, plus the ground commands 100, 101, 200, 201.
TEST(HessiNode, DbcCommandDictionaryMatchesParameterTable_HESSI_7_1_R2) {
    std::ifstream in(PIL_SOURCE_DIR "/fsw/icd/hessi.dbc");
    ASSERT_TRUE(in.good());
    std::string line, val;
    while (std::getline(in, line))
        if (line.rfind("VAL_ 289 PARAM_ID ", 0) == 0) val = line;
    ASSERT_FALSE(val.empty());
    std::map<int, std::string> names;
    const std::regex item(R"((\d+) \"(\w+)\")");
    for (std::sregex_iterator it(val.begin(), val.end(), item), end; it != end; ++it)
        names[std::stoi((*it)[1])] = (*it)[2];
    for (int id = 1; id < HESSI_PARAM_COUNT; ++id) {
        ASSERT_NE(HESSI_PARAM_DEFS[id].name, nullptr) << id;
        EXPECT_EQ(names[id], HESSI_PARAM_DEFS[id].name) << "param id " << id;
    }
    EXPECT_EQ(names[100], "GROUND_MODE");
    EXPECT_EQ(names[101], "SUN_SENSOR_TOGGLE");
    EXPECT_EQ(names[200], "TABLE_COMMIT");
    EXPECT_EQ(names[201], "TABLE_ABORT");
    EXPECT_EQ(names.size(), size_t(HESSI_PARAM_COUNT - 1 + 4));
}

// DESIGN.md sec 3: telemetry carries the parameter table in effect, one entry per tick, cycling.
TEST(HessiNode, ParameterTableInTelemetry) {
    Node n;
    std::set<int> seen;
    for (uint32_t k = 0; k < 60; ++k) {
        auto out = tick(n, k);
        const auto* p = find(out, HESSI_ICD_TLM_PARAM_FRAME_ID);
        ASSERT_NE(p, nullptr);
        hessi_icd_tlm_param_t m{};
        hessi_icd_tlm_param_unpack(&m, p->data, p->dlc);
        seen.insert(m.tlm_param_id);
        if (m.tlm_param_id == HESSI_P_ACQ_GAIN) {
            EXPECT_FLOAT_EQ(m.tlm_param_value, 1e11f);
        }
    }
    for (int id = 1; id < HESSI_PARAM_COUNT; ++id) EXPECT_TRUE(seen.count(id)) << id;
    EXPECT_TRUE(seen.count(100));
    EXPECT_TRUE(seen.count(101));
}

// DESIGN.md sec 4 (pre-run handshake): PING is answered by HELLO with the session echoed; the
// handshake is not simulation traffic and does not change the tick-0 answer.
TEST(HessiNode, PingAnsweredWithHelloNotCounted) {
    Node n;
    hessi_icd_ping_t p{};
    p.ping_session = 0xC0FFEEu;
    uint8_t b[8];
    auto out = n.rx(frame(HESSI_ICD_PING_FRAME_ID, b, hessi_icd_ping_pack(b, &p, 8)));
    ASSERT_EQ(out.size(), 1u);
    ASSERT_EQ(out[0].id, HESSI_ICD_HELLO_ACS_FRAME_ID);
    hessi_icd_hello_acs_t h{};
    hessi_icd_hello_acs_unpack(&h, out[0].data, out[0].dlc);
    EXPECT_EQ(h.hello_session, 0xC0FFEEu);
    EXPECT_EQ(h.hello_icd_version, HESSI_ICD_VERSION);
    out = tick(n, 0);
    hessi_icd_done_acs_t d{};
    hessi_icd_done_acs_unpack(&d, out.back().data, out.back().dlc);
    EXPECT_EQ(d.done_rx_frames, 7u);  // SC_TIME, MAG, CSS_A, CSS_B, FSS_ANA, FSS_DIG, STEP; not the PING
}

namespace {

// Digest sec 6.3 control internals: TLM_CTRL every tick with an incrementing sequence counter,
// TLM_TAU once a second (ticks 4, 12, ...); values are the node's own states to within half an LSB,
// and time in mode counts whole ticks (t_in_mode = k h, h = 0.125 s, HESSI-7.3-R2).
TEST(HessiNode, ControlInternalsTelemetry_HESSI_7_3_R2) {
    Node n;
    int taus = 0;
    for (uint32_t k = 0; k < 40; ++k) {
        auto out = tick(n, k);
        const auto* c = find(out, HESSI_ICD_TLM_CTRL_FRAME_ID);
        ASSERT_NE(c, nullptr) << "tick " << k;
        EXPECT_EQ(c->dlc, HESSI_ICD_TLM_CTRL_LENGTH);
        hessi_icd_tlm_ctrl_t m{};
        ASSERT_EQ(hessi_icd_tlm_ctrl_unpack(&m, c->data, c->dlc), 0);
        EXPECT_EQ(m.tlm_ctrl_seq, uint8_t(k));
        EXPECT_EQ(m.t_in_mode, uint16_t(std::lround(0.125 * k)));  // Acquisition since tick 0
        EXPECT_NEAR(m.gamma_f * 5e-5, n.acs->ctrl.law.gamma_f, 2.5e-5);
        EXPECT_NEAR(m.beta_pt * 5e-5, n.acs->ctrl.beta_pt, 2.5e-5);
        EXPECT_EQ(m.fine_source, 0u);  // dark Sun sensors: no fine source
        EXPECT_EQ(m.beta_valid, 0u);
        EXPECT_EQ(m.point_on, 0u);     // Acquisition: no Normal pointing control
        const auto* t = find(out, HESSI_ICD_TLM_TAU_FRAME_ID);
        EXPECT_EQ(t != nullptr, k % 8 == 4) << "tick " << k;
        if (t) {
            hessi_icd_tlm_tau_t u{};
            ASSERT_EQ(hessi_icd_tlm_tau_unpack(&u, t->data, t->dlc), 0);
            EXPECT_EQ(u.tlm_tau_seq, uint8_t(taus++));
            EXPECT_NEAR(u.tau_x * 1e-5, n.acs->ctrl.law.tau[0], 0.5e-5);
            EXPECT_NEAR(u.deweight / 255.0, n.acs->ctrl.law.fine.deweight, 0.5 / 255.0);
        }
    }
    EXPECT_EQ(taus, 5);
}

}  // namespace
