// Unit tests: GRO OBC ground-command dictionary and decoder (seed App. D; digest F sec 1.4, 5, 5.1, 6.4).
// Requirements: GRO-D-R1 (every App. D command), GRO-D-R2 (defaults), GRO-D-R3 (types), GRO-D-R4 (mode
// commands -> ACADMDG), GRO-D-R5 (ranges), GRO-D-R6 (multi-variable atomic), GRO-D-R7 (ack every command);
// verification ideas V-D-01, V-D-02, V-D-03, V-D-05 (frame level), V-D-06.
// Expected values: kAppD is a transcription of the digest F sec 5 table (D001-D187: mnemonic, variable,
// type, value, "(default)"); kAdd are the project additions written out by hand from the dictionary
// decisions. Neither is read from the generated C table (gro_cmd_table.c); the wire encoding (opcode =
// row number, 200 + n for additions; CMD_TYPE codes) is the ICD of gro_cmd.h / gro.dbc, also typed here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include "gro_cmd.h"
#include "gro_icd.h"
}

namespace {

enum WType { kByte = 1, kL1 = 2, kI4 = 3, kR4 = 4, kR8 = 5 };

struct AppDRow {
    const char *id;
    const char *mnemonic;
    const char *var;   // App. D variable (ACADMD = mode commands)
    int elem;          // 1-based, 0 = scalar
    WType type;
    const char *value; // App. D Value column: fixed value ("1"/"0" for T/F), a range "a..b", or a listed value
    bool is_default;   // "(default)" in the description
    const char *var2;  // second variable of a "+" row, "" if none
    int elem2;
    double val2;
};

// Digest F sec 5, rows D001-D187 (T -> "1", F -> "0").
const AppDRow kAppD[] = {
    {"D001", "ATTHOLD", "IAH", 0, kByte, "1", true, "", 0, 0.0},
    {"D002", "ATTNO", "IAH", 0, kByte, "0", false, "", 0, 0.0},
    {"D003", "AZBIAS", "AZBIAS", 0, kR4, "0.0", false, "", 0, 0.0},
    {"D004", "BIAZ0", "BIAZ", 0, kByte, "0", true, "", 0, 0.0},
    {"D005", "BIAZPI", "BIAZ", 0, kByte, "1", false, "", 0, 0.0},
    {"D006", "B0", "B0", 0, kI4, "0", false, "", 0, 0.0},
    {"D007", "B1OFF", "B1ON", 0, kL1, "0", false, "", 0, 0.0},
    {"D008", "B1ON", "B1ON", 0, kL1, "1", true, "", 0, 0.0},
    {"D009", "B2OFF", "B2ON", 0, kL1, "0", true, "", 0, 0.0},
    {"D010", "B2ON", "B2ON", 0, kL1, "1", false, "", 0, 0.0},
    {"D011", "CSLX", "CSL", 1, kI4, "0", false, "", 0, 0.0},
    {"D012", "CSLY", "CSL", 2, kI4, "0", false, "", 0, 0.0},
    {"D013", "CSLZ", "CSL", 3, kI4, "0", false, "", 0, 0.0},
    {"D014", "CSS1DIS", "CSSON", 1, kL1, "0", false, "", 0, 0.0},
    {"D015", "CSS1EN", "CSSON", 1, kL1, "1", true, "", 0, 0.0},
    {"D016", "CSS2DIS", "CSSON", 2, kL1, "0", false, "", 0, 0.0},
    {"D017", "CSS2EN", "CSSON", 2, kL1, "1", true, "", 0, 0.0},
    {"D018", "CSS3DIS", "CSSON", 3, kL1, "0", false, "", 0, 0.0},
    {"D019", "CSS3EN", "CSSON", 3, kL1, "1", true, "", 0, 0.0},
    {"D020", "CSS4DIS", "CSSON", 4, kL1, "0", false, "", 0, 0.0},
    {"D021", "CSS4EN", "CSSON", 4, kL1, "1", true, "", 0, 0.0},
    {"D022", "C1BREAK", "CBT", 1, kL1, "1", false, "", 0, 0.0},
    {"D023", "C1TRACK", "CBT", 1, kL1, "0", true, "", 0, 0.0},
    {"D024", "C2BREAK", "CBT", 2, kL1, "1", false, "", 0, 0.0},
    {"D025", "C2TRACK", "CBT", 2, kL1, "0", true, "", 0, 0.0},
    {"D026", "ELBIAS", "ELBIAS", 0, kR4, "0.0", false, "", 0, 0.0},
    {"D027", "FLTROFF", "FLTRON", 0, kL1, "0", false, "", 0, 0.0},
    {"D028", "FLTRON", "FLTRON", 0, kL1, "1", true, "", 0, 0.0},
    {"D029", "FSSDIS", "FSSON", 0, kL1, "0", false, "", 0, 0.0},
    {"D030", "FSSEN", "FSSON", 0, kL1, "1", true, "", 0, 0.0},
    {"D031", "FSSOFF", "IFSF", 0, kL1, "1", false, "", 0, 0.0},
    {"D032", "FSSON", "IFSF", 0, kL1, "0", false, "", 0, 0.0},
    {"D033", "GREFX1", "GREF", 1, kR4, "0.0", false, "", 0, 0.0},
    {"D034", "GREFY1", "GREF", 2, kR4, "0.0", false, "", 0, 0.0},
    {"D035", "GREFZ1", "GREF", 3, kR4, "0.0", false, "", 0, 0.0},
    {"D036", "GREFX2", "GREF", 4, kR4, "0.0", false, "", 0, 0.0},
    {"D037", "GREFY2", "GREF", 5, kR4, "0.0", false, "", 0, 0.0},
    {"D038", "GREFZ2", "GREF", 6, kR4, "0.0", false, "", 0, 0.0},
    {"D039", "GY1HI", "SENSTA", 1, kI4, "1", false, "", 0, 0.0},
    {"D040", "GY1LO", "SENSTA", 1, kI4, "0", true, "", 0, 0.0},
    {"D041", "GY2HI", "SENSTA", 2, kI4, "1", false, "", 0, 0.0},
    {"D042", "GY2LO", "SENSTA", 2, kI4, "0", true, "", 0, 0.0},
    {"D043", "GY3HI", "SENSTA", 3, kI4, "1", false, "", 0, 0.0},
    {"D044", "GY3LO", "SENSTA", 3, kI4, "0", true, "", 0, 0.0},
    {"D045", "HGAZ", "CANAZ", 0, kR4, "0.0", false, "", 0, 0.0},
    {"D046", "HGAEL", "CANEL", 0, kR4, "0.0", false, "", 0, 0.0},
    {"D047", "HGAOFF", "HGAON", 0, kL1, "0", false, "", 0, 0.0},
    {"D048", "HGAON", "HGAON", 0, kL1, "1", true, "", 0, 0.0},
    {"D049", "HN1", "HN", 0, kByte, "0", false, "", 0, 0.0},
    {"D050", "HN2", "HN", 0, kByte, "1", true, "", 0, 0.0},
    {"D051", "ICOMEN", "ICOM", 0, kByte, "1", false, "", 0, 0.0},
    {"D052", "ICOMDIS", "ICOM", 0, kByte, "0", false, "", 0, 0.0},
    {"D053", "IRU1DIS", "IRUON", 1, kL1, "0", false, "", 0, 0.0},
    {"D054", "IRU1EN", "IRUON", 1, kL1, "1", true, "", 0, 0.0},
    {"D055", "IRU2DIS", "IRUON", 2, kL1, "0", false, "", 0, 0.0},
    {"D056", "IRU2EN", "IRUON", 2, kL1, "1", true, "", 0, 0.0},
    {"D057", "IRU3DIS", "IRUON", 3, kL1, "0", false, "", 0, 0.0},
    {"D058", "IRU3EN", "IRUON", 3, kL1, "1", true, "", 0, 0.0},
    {"D059", "LONGPUL", "ACTPULSE", 0, kR4, "2.048", false, "", 0, 0.0},
    {"D060", "MAG1DIS", "MAGON", 1, kL1, "0", false, "", 0, 0.0},
    {"D061", "MAG1EN", "MAGON", 1, kL1, "1", true, "", 0, 0.0},
    {"D062", "MAG2DIS", "MAGON", 2, kL1, "0", true, "", 0, 0.0},
    {"D063", "MAG2EN", "MAGON", 2, kL1, "1", false, "", 0, 0.0},
    {"D064", "MAGFIGA", "MAGFIG", 0, kI4, "0", true, "", 0, 0.0},
    {"D065", "MAGFIGB", "MAGFIG", 0, kI4, "1", false, "", 0, 0.0},
    {"D066", "M0", "M0", 0, kI4, "0", false, "", 0, 0.0},
    {"D067", "MTA1DIS", "MTAON", 1, kL1, "0", false, "", 0, 0.0},
    {"D068", "MTA1EN", "MTAON", 1, kL1, "1", true, "", 0, 0.0},
    {"D069", "MTA2DIS", "MTAON", 2, kL1, "0", false, "", 0, 0.0},
    {"D070", "MTA2EN", "MTAON", 2, kL1, "1", true, "", 0, 0.0},
    {"D071", "MTA3DIS", "MTAON", 3, kL1, "0", false, "", 0, 0.0},
    {"D072", "MTA3EN", "MTAON", 3, kL1, "1", true, "", 0, 0.0},
    {"D073", "NORMAN", "ACADMD", 0, kI4, "3", false, "", 0, 0.0},
    {"D074", "NORPNT", "ACADMD", 0, kI4, "2", true, "", 0, 0.0},
    {"D075", "NPITOFF", "CLLTN", 2, kL1, "0", true, "", 0, 0.0},
    {"D076", "NPITON", "CLLTN", 2, kL1, "1", false, "", 0, 0.0},
    {"D077", "NROLLOFF", "CLLTN", 1, kL1, "0", true, "", 0, 0.0},
    {"D078", "NROLLON", "CLLTN", 1, kL1, "1", false, "", 0, 0.0},
    {"D079", "NYAWOFF", "CLLTN", 3, kL1, "0", true, "", 0, 0.0},
    {"D080", "NYAWON", "CLLTN", 3, kL1, "1", false, "", 0, 0.0},
    {"D081", "OATDIS", "OATEN", 0, kL1, "0", true, "", 0, 0.0},
    {"D082", "OATEN", "OATEN", 0, kL1, "1", false, "", 0, 0.0},
    {"D083", "OAT1OFF", "CHL", 1, kL1, "0", true, "", 0, 0.0},
    {"D084", "OAT1ON", "CHL", 1, kL1, "1", false, "", 0, 0.0},
    {"D085", "OAT2OFF", "CHL", 2, kL1, "0", true, "", 0, 0.0},
    {"D086", "OAT2ON", "CHL", 2, kL1, "1", false, "", 0, 0.0},
    {"D087", "OAT3OFF", "CHL", 3, kL1, "0", true, "", 0, 0.0},
    {"D088", "OAT3ON", "CHL", 3, kL1, "1", false, "", 0, 0.0},
    {"D089", "OAT4OFF", "CHL", 4, kL1, "0", true, "", 0, 0.0},
    {"D090", "OAT4ON", "CHL", 4, kL1, "1", false, "", 0, 0.0},
    {"D091", "OBCOFF", "OBCOKAY", 0, kL1, "0", false, "", 0, 0.0},
    {"D092", "OBCON", "OBCOKAY", 0, kL1, "1", true, "", 0, 0.0},
    {"D093", "ORBCON", "ACADMD", 0, kI4, "9", false, "", 0, 0.0},
    {"D094", "PITCHDIS", "ACTPIT", 0, kL1, "0", true, "", 0, 0.0},
    {"D095", "PITCHEN", "ACTPIT", 0, kL1, "1", false, "", 0, 0.0},
    {"D096", "PM111", "PM11", 1, kR4, "0", false, "", 0, 0.0},
    {"D097", "PM115", "PM11", 5, kR4, "0", false, "", 0, 0.0},
    {"D098", "PM119", "PM11", 9, kR4, "0", false, "", 0, 0.0},
    {"D099", "PPITOFF", "CLLTP", 2, kL1, "0", true, "", 0, 0.0},
    {"D100", "PPITON", "CLLTP", 2, kL1, "1", false, "", 0, 0.0},
    {"D101", "PROLLOFF", "CLLTP", 1, kL1, "0", true, "", 0, 0.0},
    {"D102", "PROLLON", "CLLTP", 1, kL1, "1", false, "", 0, 0.0},
    {"D103", "PYAWOFF", "CLLTP", 3, kL1, "0", true, "", 0, 0.0},
    {"D104", "PYAWON", "CLLTP", 3, kL1, "1", false, "", 0, 0.0},
    {"D105", "Q1", "DINIT", 1, kR4, "0.0", false, "", 0, 0.0},
    {"D106", "Q2", "DINIT", 2, kR4, "0.0", false, "", 0, 0.0},
    {"D107", "Q3", "DINIT", 3, kR4, "0.0", false, "", 0, 0.0},
    {"D108", "Q4", "DINIT", 4, kR4, "1.0", false, "", 0, 0.0},
    {"D109", "RAXDIS", "ISCAN", 0, kL1, "0", true, "", 0, 0.0},
    {"D110", "RAXEN", "ISCAN", 0, kL1, "1", false, "", 0, 0.0},
    {"D111", "ROLLDIS", "ACTROLL", 0, kL1, "0", true, "", 0, 0.0},
    {"D112", "ROLLEN", "ACTROLL", 0, kL1, "1", false, "", 0, 0.0},
    {"D113", "RW1DIS", "RWON", 1, kL1, "0", false, "", 0, 0.0},
    {"D114", "RW1EN", "RWON", 1, kL1, "1", true, "", 0, 0.0},
    {"D115", "RW1OSDIS", "RWOS", 1, kL1, "0", true, "", 0, 0.0},
    {"D116", "RW1OSEN", "RWOS", 1, kL1, "1", false, "", 0, 0.0},
    {"D117", "RW2DIS", "RWON", 2, kL1, "0", false, "", 0, 0.0},
    {"D118", "RW2EN", "RWON", 2, kL1, "1", true, "", 0, 0.0},
    {"D119", "RW2OSDIS", "RWOS", 2, kL1, "0", true, "", 0, 0.0},
    {"D120", "RW2OSEN", "RWOS", 2, kL1, "1", false, "", 0, 0.0},
    {"D121", "RW3DIS", "RWON", 3, kL1, "0", false, "", 0, 0.0},
    {"D122", "RW3EN", "RWON", 3, kL1, "1", true, "", 0, 0.0},
    {"D123", "RW3OSDIS", "RWOS", 3, kL1, "0", true, "", 0, 0.0},
    {"D124", "RW3OSEN", "RWOS", 3, kL1, "1", false, "", 0, 0.0},
    {"D125", "RW4DIS", "RWON", 4, kL1, "0", false, "", 0, 0.0},
    {"D126", "RW4EN", "RWON", 4, kL1, "1", true, "", 0, 0.0},
    {"D127", "RW4OSDIS", "RWOS", 4, kL1, "0", true, "", 0, 0.0},
    {"D128", "RW4OSEN", "RWOS", 4, kL1, "1", false, "", 0, 0.0},
    {"D129", "SAFEH", "ACADMD", 0, kI4, "5", false, "", 0, 0.0},
    {"D130", "SA1DIS", "SAON", 1, kL1, "0", false, "", 0, 0.0},
    {"D131", "SA1EN", "SAON", 1, kL1, "1", true, "", 0, 0.0},
    {"D132", "SA1INDIS", "MODESA", 1, kI4, "0", false, "", 0, 0.0},
    {"D133", "SA1INEN", "MODESA", 1, kI4, "4", false, "SAMOVE", 1, 0.0},
    {"D134", "SA1NEG", "SAMOVE", 1, kR4, "0.0..1.754", false, "MODESA", 1, 3.0},
    {"D135", "SA1PER", "SAPER", 1, kR4, "4..512 (2^n)", false, "", 0, 0.0},
    {"D136", "SA1POS", "SAMOVE", 1, kR4, "0.0..1.754", false, "MODESA", 1, 3.0},
    {"D137", "SA1STOP", "MODESA", 1, kI4, "0", false, "", 0, 0.0},
    {"D138", "SA2DIS", "SAON", 2, kL1, "0", false, "", 0, 0.0},
    {"D139", "SA2EN", "SAON", 2, kL1, "1", true, "", 0, 0.0},
    {"D140", "SA2INDIS", "MODESA", 2, kI4, "0", false, "", 0, 0.0},
    {"D141", "SA2INEN", "MODESA", 2, kI4, "4", false, "SAMOVE", 2, 0.0},
    {"D142", "SA2NEG", "SAMOVE", 2, kR4, "0.0..1.754", false, "MODESA", 2, 3.0},
    {"D143", "SA2PER", "SAPER", 2, kR4, "4..512 (2^n)", false, "", 0, 0.0},
    {"D144", "SA2POS", "SAMOVE", 2, kR4, "0.0..1.754", false, "MODESA", 2, 3.0},
    {"D145", "SA2STOP", "MODESA", 2, kI4, "0", false, "", 0, 0.0},
    {"D146", "SC1CLOSE", "SCSHUT", 1, kL1, "0", false, "", 0, 0.0},
    {"D147", "SC1OPEN", "SCSHUT", 1, kL1, "1", true, "", 0, 0.0},
    {"D148", "SC1THRES", "SCTHRES", 1, kI4, "0..3", true, "", 0, 0.0},
    {"D149", "SC2CLOSE", "SCSHUT", 2, kL1, "0", false, "", 0, 0.0},
    {"D150", "SC2OPEN", "SCSHUT", 2, kL1, "1", true, "", 0, 0.0},
    {"D151", "SC2THRES", "SCTHRES", 2, kI4, "0..3", true, "", 0, 0.0},
    {"D152", "SHRTPUL", "ACTPULSE", 0, kR4, "0.256", false, "", 0, 0.0},
    {"D153", "STAND", "ACADMD", 0, kI4, "1", false, "", 0, 0.0},
    {"D154", "SUNREF", "ACADMD", 0, kI4, "4", false, "", 0, 0.0},
    {"D155", "TAM1", "SELMAG", 0, kI4, "1", true, "", 0, 0.0},
    {"D156", "TAM2", "SELMAG", 0, kI4, "2", false, "", 0, 0.0},
    {"D157", "TCPOFF", "TCPINIT", 0, kL1, "0", false, "", 0, 0.0},
    {"D158", "TCPON", "TCPINIT", 0, kL1, "1", true, "", 0, 0.0},
    {"D159", "TDRSE", "ITDRS", 0, kByte, "0", true, "", 0, 0.0},
    {"D160", "TDRSW", "ITDRS", 0, kByte, "1", false, "", 0, 0.0},
    {"D161", "THRCOM", "ACADMD", 0, kI4, "8", false, "", 0, 0.0},
    {"D162", "THRMAN", "ACADMD", 0, kI4, "6", false, "", 0, 0.0},
    {"D163", "TTURN", "TTURN", 0, kR8, "0", false, "", 0, 0.0},
    {"D164", "VGX", "VG", 1, kR4, "0.0", false, "", 0, 0.0},
    {"D165", "VGY", "VG", 2, kR4, "0.0", false, "", 0, 0.0},
    {"D166", "VGZ", "VG", 3, kR4, "0.0", false, "", 0, 0.0},
    {"D167", "VRX", "VR", 1, kR4, "0.0", false, "", 0, 0.0},
    {"D168", "VRY", "VR", 2, kR4, "0.0", false, "", 0, 0.0},
    {"D169", "VRZ", "VR", 3, kR4, "0.0", false, "", 0, 0.0},
    {"D170", "VELCON", "ACADMD", 0, kI4, "7", false, "", 0, 0.0},
    {"D171", "WCX", "WCI", 1, kR4, "0.0", false, "", 0, 0.0},
    {"D172", "WCY", "WCI", 2, kR4, "0.0", false, "", 0, 0.0},
    {"D173", "WCZ", "WCI", 3, kR4, "0.0", false, "", 0, 0.0},
    {"D174", "XCHANA", "IGY", 1, kByte, "0", true, "", 0, 0.0},
    {"D175", "XCHANB", "IGY", 1, kByte, "1", false, "", 0, 0.0},
    {"D176", "XGYDIS", "IGF", 1, kL1, "1", false, "", 0, 0.0},
    {"D177", "XGYEN", "IGF", 1, kL1, "0", true, "", 0, 0.0},
    {"D178", "YAWDIS", "ACTYAW", 0, kL1, "0", true, "", 0, 0.0},
    {"D179", "YAWEN", "ACTYAW", 0, kL1, "1", false, "", 0, 0.0},
    {"D180", "YCHANA", "IGY", 2, kByte, "0", true, "", 0, 0.0},
    {"D181", "YCHANB", "IGY", 2, kByte, "1", false, "", 0, 0.0},
    {"D182", "YGYDIS", "IGF", 2, kL1, "1", false, "", 0, 0.0},
    {"D183", "YGYEN", "IGF", 2, kL1, "0", true, "", 0, 0.0},
    {"D184", "ZCHANA", "IGY", 3, kByte, "0", true, "", 0, 0.0},
    {"D185", "ZCHANB", "IGY", 3, kByte, "1", false, "", 0, 0.0},
    {"D186", "ZGYDIS", "IGF", 3, kL1, "1", false, "", 0, 0.0},
    {"D187", "ZGYEN", "IGF", 3, kL1, "0", true, "", 0, 0.0},
};

// Project additions A001.. (digest F sec 5.1 "Variables other sections need"); written out by hand.
struct AddRow {
    const char *id;
    const char *mnemonic;
    const char *var;   // field-style name used by Ref() below
    int elem;
    WType type;
    bool fixed;        // fixed-value command (value = lo)
    double lo, hi;     // inclusive range for parametric rows
    double boot;       // boot value
};

const double kPi = 3.14159265;
const AddRow kAdd[] = {
    {"A001", "MODE", "ACADMD", 0, kI4, false, 1, 9, 0},
    {"A002", "ENATTER", "ENATTER", 0, kL1, false, 0, 1, 1},
    {"A003", "ENGYCOMP", "ENGYCOMP", 0, kL1, false, 0, 1, 1},
    {"A004", "ENGYBAK", "ENGYBAK", 0, kL1, false, 0, 1, 1},
    {"A005", "FAILW", "FAILW", 0, kI4, false, 0, 4, 0},
    {"A006", "ZWHOFF1", "ZWHOFF", 1, kL1, false, 0, 1, 1},
    {"A007", "ZWHOFF2", "ZWHOFF", 2, kL1, false, 0, 1, 1},
    {"A008", "ZWHOFF3", "ZWHOFF", 3, kL1, false, 0, 1, 1},
    {"A009", "ZWHOFF4", "ZWHOFF", 4, kL1, false, 0, 1, 1},
    {"A010", "CMDANT", "CMDANT", 0, kL1, false, 0, 1, 0},
    {"A011", "CMDWHE", "CMDWHE", 0, kL1, false, 0, 1, 0},
    {"A012", "CMDMAG", "CMDMAG", 0, kL1, false, 0, 1, 0},
    {"A013", "CMDBKT", "CMDBKT", 0, kL1, false, 0, 1, 0},
    {"A014", "SCRESET", "SCRESET", 0, kL1, true, 1, 1, 0},
    {"A015", "AECT1", "AECT", 1, kR4, false, 0, kPi, 0.0349},
    {"A016", "AECT2", "AECT", 2, kR4, false, 0, kPi, 0.349},
    {"A017", "AECT3", "AECT", 3, kR4, false, 0, kPi, 0.0873},
    {"A018", "AECT4", "AECT", 4, kR4, false, 0, kPi, 0.0873},
    {"A019", "AECT5", "AECT", 5, kR4, false, 0, kPi, 0.0873},
    {"A020", "AECT6", "AECT", 6, kR4, false, 0, kPi, 0.0873},
    {"A021", "ARCT1", "ARCT", 1, kR4, false, 0, 0.1, 0.0035},
    {"A022", "ARCT2", "ARCT", 2, kR4, false, 0, 0.1, 0.0175},
    {"A023", "ARCT3", "ARCT", 3, kR4, false, 0, 0.1, 0.0087},
    {"A024", "ARCT4", "ARCT", 4, kR4, false, 0, 0.1, 0.0087},
    {"A025", "ARCT5", "ARCT", 5, kR4, false, 0, 0.1, 0.0087},
    {"A026", "ARCT6", "ARCT", 6, kR4, false, 0, 0.1, 0.0087},
    {"A027", "GCCT1", "GCCT", 1, kR4, false, 0, 0.1, 0.0002},
    {"A028", "GCCT2", "GCCT", 2, kR4, false, 0, 0.1, 0.0002},
    {"A029", "GCCT3", "GCCT", 3, kR4, false, 0, 0.1, 0.0002},
    {"A030", "GCCT4", "GCCT", 4, kR4, false, 0, 0.1, 0.0002},
    {"A031", "GCCT5", "GCCT", 5, kR4, false, 0, 0.1, 0.0002},
    {"A032", "GCCT6", "GCCT", 6, kR4, false, 0, 0.1, 0.0002},
    {"A033", "SGCL1", "SGCL", 1, kI4, false, 0, 65535, 10},
    {"A034", "SGCL2", "SGCL", 2, kI4, false, 0, 65535, 10},
    {"A035", "SGCL3", "SGCL", 3, kI4, false, 0, 65535, 10},
    {"A036", "SGCL4", "SGCL", 4, kI4, false, 0, 65535, 10},
    {"A037", "SGCL5", "SGCL", 5, kI4, false, 0, 65535, 10},
    {"A038", "SGCL6", "SGCL", 6, kI4, false, 0, 65535, 10},
    {"A039", "TGCL1", "TGCL", 1, kI4, false, 0, 65535, 10},
    {"A040", "TGCL2", "TGCL", 2, kI4, false, 0, 65535, 10},
    {"A041", "TGCL3", "TGCL", 3, kI4, false, 0, 65535, 10},
    {"A042", "TGCL4", "TGCL", 4, kI4, false, 0, 65535, 10},
    {"A043", "TGCL5", "TGCL", 5, kI4, false, 0, 65535, 10},
    {"A044", "TGCL6", "TGCL", 6, kI4, false, 0, 65535, 10},
    {"A045", "THGCL1", "THGCL", 1, kI4, false, 0, 65535, 10},
    {"A046", "THGCL2", "THGCL", 2, kI4, false, 0, 65535, 10},
    {"A047", "THGCL3", "THGCL", 3, kI4, false, 0, 65535, 10},
    {"A048", "THGCL4", "THGCL", 4, kI4, false, 0, 65535, 10},
    {"A049", "THGCL5", "THGCL", 5, kI4, false, 0, 65535, 10},
    {"A050", "THGCL6", "THGCL", 6, kI4, false, 0, 65535, 10},
    {"A051", "LIMKEY1", "LIMKEY", 1, kR4, false, 0, 1.5707963, 0.0873},
    {"A052", "LIMKEY2", "LIMKEY", 2, kR4, false, 0, 1.5707963, 0.0873},
    {"A053", "LIMKEY3", "LIMKEY", 3, kR4, false, 0, 1.5707963, 0.0873},
    {"A054", "LIMKEY4", "LIMKEY", 4, kR4, false, 0, 1.5707963, 0.0873},
    {"A055", "LIMKEY5", "LIMKEY", 5, kR4, false, 0, 1.5707963, 0.0873},
    {"A056", "LIMKEY6", "LIMKEY", 6, kR4, false, 0, 1.5707963, 0.0873},
    {"A057", "AERL", "AERL", 0, kI4, false, 0, 65535, 10},
    {"A058", "AQTAL", "AQTAL", 0, kI4, false, 0, 65535, 3},
    {"A059", "AQTBL", "AQTBL", 0, kI4, false, 0, 65535, 5},
    {"A060", "SBTIMEL", "SBTIMEL", 0, kI4, false, 0, 1000000, 2344},
    {"A061", "SYNCTM", "SYNCTM", 0, kR4, false, 0, 60, 1.024},
    {"A062", "LIMKEYZ", "LIMKEY2", 0, kR4, false, 0, 1.5707963, 0.0175},
    {"A063", "DBCSEL", "DBC_PATCH_ID", 0, kI4, false, 1, 65535, 0},
    {"A064", "DBCPATCH", "DBC_PATCH_VALUE", 0, kR4, false, -3.4e38, 3.4e38, 0},
    // onboard ephemeris element upload (D-059): stage body + 7 elements (R*8), then EPHLOAD commits
    {"A065", "EPHSEL", "EPH_BODY", 0, kByte, false, 0, 2, 0},
    {"A066", "EPHA", "EPH_EL", 1, kR8, false, 6378.137, 1000000, 0},
    {"A067", "EPHE", "EPH_EL", 2, kR8, false, 0, 0.99, 0},
    {"A068", "EPHI", "EPH_EL", 3, kR8, false, 0, 3.14159266, 0},
    {"A069", "EPHRAAN", "EPH_EL", 4, kR8, false, -6.28318531, 6.28318531, 0},
    {"A070", "EPHARGP", "EPH_EL", 5, kR8, false, -6.28318531, 6.28318531, 0},
    {"A071", "EPHM0", "EPH_EL", 6, kR8, false, -6.28318531, 6.28318531, 0},
    {"A072", "EPHEPOCH", "EPH_EL", 7, kR8, false, 0, 4294967295.0, 0},
    {"A073", "EPHLOAD", "EPH_LOAD_PEND", 0, kL1, true, 1, 1, 0},
    // ATTEST / ATTERR DBCs (D-069): flags and ST bits applied at once, the staged table committed by ATTLOAD
    {"A074", "AEOFF", "AEOFF", 0, kL1, false, 0, 1, 0},
    {"A075", "ATTST1", "ATT_ST", 1, kByte, false, 0, 1, 1},
    {"A076", "ATTST2", "ATT_ST", 2, kByte, false, 0, 1, 0},
    {"A077", "ATTST3", "ATT_ST", 3, kByte, false, 0, 1, 0},
    {"A078", "ATTST4", "ATT_ST", 4, kByte, false, 0, 1, 0},
    {"A079", "DCMD1", "DCMD", 1, kR4, false, -1, 1, 0},
    {"A080", "DCMD2", "DCMD", 2, kR4, false, -1, 1, 0},
    {"A081", "DCMD3", "DCMD", 3, kR4, false, -1, 1, 0},
    {"A082", "DCMD4", "DCMD", 4, kR4, false, -1, 1, 1},
    {"A083", "ATTPA0", "ATT_DBC", 1, kR8, false, 1e-20, 100, 1e-6},
    {"A084", "ATTPG0", "ATT_DBC", 2, kR8, false, 1e-30, 100, 2.35044e-13},
    {"A085", "ATTTPSNOM", "ATT_DBC", 3, kR8, false, 0.001, 86400, 32.768},
    {"A086", "ATTTPD", "ATT_DBC", 4, kR8, false, 0, 86400, 0.1},
    {"A087", "ATTTPMAX", "ATT_DBC", 5, kR8, false, 0.001, 86400, 655.36},
    {"A088", "ATTRL", "ATT_DBC", 6, kR8, false, 1e-20, 1, 5.87610763e-10},   // (5")^2
    {"A089", "ATTRU", "ATT_DBC", 7, kR8, false, 1e-20, 1, 5.87610763e-10},   // (5")^2 = RL (D-087)
    {"A090", "ATTRLM", "ATT_DBC", 8, kR8, false, 0, 1, 0.00122},
    {"A091", "ATTKS", "ATT_DBC", 9, kR8, false, 1e-9, 1, 1.5e-4},
    {"A092", "ATTVLOW", "ATT_DBC", 10, kR8, false, 1e-9, 1, 1.5e-4},
    {"A093", "ATTVHIGH", "ATT_DBC", 11, kR8, false, 1e-9, 1, 5e-3},
    {"A094", "ATTRF", "ATT_DBC", 12, kR8, false, 1e-20, 1, 1.1e-7},
    {"A095", "ATTTMD", "ATT_DBC", 13, kR8, false, 0, 10, 0.384},
    {"A096", "ATTSCP11I", "ATT_INT", 1, kI4, false, -1074, 1024, -31},
    {"A097", "ATTNFALIM", "ATT_INT", 2, kI4, false, 0, 255, 3},
    {"A098", "ATTLOAD", "ATT_LOAD_PEND", 0, kL1, true, 1, 1, 0},
    {"A099", "ATTINIT", "ATT_INIT_PEND", 0, kL1, true, 1, 1, 0},
};

// ---- access to gro_cmd_vars_t by App. D variable name (hand-written map) ----
enum CType { cU8, cI8, cBool, cI32, cF32, cF64 };
struct Ref {
    void *p;
    CType t;
};
Ref R(uint8_t &x) { return {&x, cU8}; }
Ref R(int8_t &x) { return {&x, cI8}; }
Ref R(bool &x) { return {&x, cBool}; }
Ref R(int32_t &x) { return {&x, cI32}; }
Ref R(float &x) { return {&x, cF32}; }
Ref R(double &x) { return {&x, cF64}; }

using Getter = std::function<Ref(gro_cmd_vars_t &, int)>;
#define S_(NAME, f) {NAME, [](gro_cmd_vars_t &v, int) { return R(v.f); }, 0}
#define A_(NAME, f) {NAME, [](gro_cmd_vars_t &v, int e) { return R(v.f[e - 1]); }, (int)(sizeof(((gro_cmd_vars_t *)0)->f) / sizeof(((gro_cmd_vars_t *)0)->f[0]))}
struct FieldDef {
    const char *name;
    Getter get;
    int n; // array length, 0 = scalar
};
const std::vector<FieldDef> &Fields() {
    static const std::vector<FieldDef> f = {
        S_("IAH", iah), S_("AZBIAS", azbias), S_("BIAZ", biaz), S_("B0", b0), S_("B1ON", b1on), S_("B2ON", b2on),
        A_("CSL", csl), A_("CSSON", csson), A_("CBT", cbt), S_("ELBIAS", elbias), S_("FLTRON", fltron),
        S_("FSSON", fsson), S_("IFSF", ifsf), A_("GREF", gref), A_("SENSTA", sensta), S_("CANAZ", canaz),
        S_("CANEL", canel), S_("HGAON", hgaon), S_("HN", hn), S_("ICOM", icom), A_("IRUON", iruon),
        S_("ACTPULSE", actpulse), A_("MAGON", magon), S_("MAGFIG", magfig), S_("M0", m0), A_("MTAON", mtaon),
        S_("ACADMD", acadmdg) /* GRO-D-R4 */, A_("CLLTN", clltn), S_("OATEN", oaten), A_("CHL", chl),
        S_("OBCOKAY", obcokay), S_("ACTPIT", actpit), A_("PM11", pm11), A_("CLLTP", clltp), A_("DINIT", dinit),
        S_("ISCAN", iscan), S_("ACTROLL", actroll), A_("RWON", rwon), A_("RWOS", rwos), A_("SAON", saon),
        A_("MODESA", modesa), A_("SAMOVE", samove), A_("SADIR", sadir), A_("SAPER", saper), A_("SCSHUT", scshut),
        A_("SCTHRES", scthres), S_("SELMAG", selmag), S_("TCPINIT", tcpinit), S_("ITDRS", itdrs), S_("TTURN", tturn),
        A_("VG", vg), A_("VR", vr), A_("WCI", wci), A_("IGY", igy), A_("IGF", igf), S_("ACTYAW", actyaw),
        S_("ENATTER", enatter), S_("ENGYCOMP", engycomp), S_("ENGYBAK", engybak), S_("FAILW", failw),
        A_("ZWHOFF", zwhoff), S_("CMDANT", cmdant), S_("CMDWHE", cmdwhe), S_("CMDMAG", cmdmag), S_("CMDBKT", cmdbkt),
        S_("SCRESET", screset), A_("AECT", aect), A_("ARCT", arct), A_("GCCT", gcct), A_("SGCL", sgcl),
        A_("TGCL", tgcl), A_("THGCL", thgcl), A_("LIMKEY", limkey), S_("AERL", aerl), S_("AQTAL", aqtal),
        S_("AQTBL", aqtbl), S_("SBTIMEL", sbtimel), S_("SYNCTM", synctm), S_("LIMKEY2", limkey2),
        S_("DBC_PATCH_ID", dbc_patch_id), S_("DBC_PATCH_VALUE", dbc_patch_value), S_("DBC_PATCH_PEND", dbc_patch_pend),
        S_("EPH_BODY", eph_body), A_("EPH_EL", eph_el), S_("EPH_LOAD_PEND", eph_load_pend),
        S_("AEOFF", aeoff), A_("ATT_ST", att_st), A_("DCMD", dcmd), A_("ATT_DBC", att_dbc), A_("ATT_INT", att_int),
        S_("ATT_LOAD_PEND", att_load_pend), S_("ATT_INIT_PEND", att_init_pend),
    };
    return f;
}
#undef S_
#undef A_

Ref Field(gro_cmd_vars_t &v, const std::string &name, int elem) {
    for (const auto &f : Fields()) {
        if (name == f.name) {
            EXPECT_TRUE(f.n == 0 ? elem == 0 : (elem >= 1 && elem <= f.n)) << name << "(" << elem << ")";
            return f.get(v, f.n == 0 ? 0 : std::max(1, std::min(elem, f.n)));
        }
    }
    ADD_FAILURE() << "no field for " << name;
    return {nullptr, cU8};
}

double Get(Ref r) {
    switch (r.t) {
    case cU8: return *(uint8_t *)r.p;
    case cI8: return *(int8_t *)r.p;
    case cBool: return *(bool *)r.p ? 1.0 : 0.0;
    case cI32: return *(int32_t *)r.p;
    case cF32: return *(float *)r.p;
    case cF64: return *(double *)r.p;
    }
    return NAN;
}
void Set(Ref r, double x) {
    switch (r.t) {
    case cU8: *(uint8_t *)r.p = (uint8_t)x; break;
    case cI8: *(int8_t *)r.p = (int8_t)x; break;
    case cBool: *(bool *)r.p = x > 0.5; break;
    case cI32: *(int32_t *)r.p = (int32_t)x; break;
    case cF32: *(float *)r.p = (float)x; break;
    case cF64: *(double *)r.p = x; break;
    }
}
// A value different from x that the type can hold (to make every write observable).
double Other(Ref r, double x) { return r.t == cBool ? (x > 0.5 ? 0.0 : 1.0) : (x > 0.5 ? x - 1.0 : x + 1.0); }

// ---- one uniform view of a dictionary row ----
struct Write {
    std::string var;
    int elem;
    double value;
};
struct Cmd {
    std::string id, mnemonic;
    uint16_t opcode;
    WType type;
    bool param;
    double fixed;            // fixed commands
    double lo, hi;           // parametric range (+-inf when the project range is wider than the probes)
    bool allowed_set;        // SAnPER
    std::string var;
    int elem;
    std::vector<Write> side; // GRO-D-R6 extra writes
};

bool IsParamAppD(const AppDRow &r) {
    // project rule (digest F sec 5): ranges, R*4/R*8 uplinked values (not the two ACT pulse constants), and
    // the count parameters B0, M0, CSLx are parametric; everything else sets the listed value.
    const std::string m = r.mnemonic, v = r.value;
    if (v.find("..") != std::string::npos) return true;
    if ((r.type == kR4 || r.type == kR8) && m != "LONGPUL" && m != "SHRTPUL") return true;
    return m == "B0" || m == "M0" || m == "CSLX" || m == "CSLY" || m == "CSLZ";
}

std::vector<Cmd> AllCmds() {
    std::vector<Cmd> out;
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto &r : kAppD) {
        Cmd c;
        c.id = r.id;
        c.mnemonic = r.mnemonic;
        c.opcode = (uint16_t)std::stoi(std::string(r.id).substr(1)); // Dnnn -> nnn (ICD)
        c.type = r.type;
        c.param = IsParamAppD(r);
        c.var = r.var;
        c.elem = r.elem;
        c.fixed = c.param ? 0.0 : std::stod(r.value);
        c.lo = -inf;
        c.hi = inf;
        c.allowed_set = std::string(r.value).find("2^n") != std::string::npos;
        std::smatch m;
        const std::string v = r.value;
        if (!c.allowed_set && std::regex_match(v, m, std::regex(R"(([\d.]+)\.\.([\d.]+))"))) {
            c.lo = std::stod(m[1]);
            c.hi = std::stod(m[2]);
        }
        if (r.var2[0] != '\0') c.side.push_back({r.var2, r.elem2, r.val2});
        // SADIR: direction of SAnNEG / SAnPOS (project decision, digest 5.1 "add a direction variable")
        const std::string mn = r.mnemonic;
        if (mn == "SA1NEG" || mn == "SA2NEG") c.side.push_back({"SADIR", r.elem, 1.0});
        if (mn == "SA1POS" || mn == "SA2POS") c.side.push_back({"SADIR", r.elem, 0.0});
        // VG / VR: project ranges in SI (D-069: App. D's "counts" conflict with the W formulas)
        if (mn == "VGX" || mn == "VGY" || mn == "VGZ") {
            c.lo = 0.0;
            c.hi = 1e-6;
        }
        if (mn == "VRX" || mn == "VRY" || mn == "VRZ") {
            c.lo = 0.0;
            c.hi = 1e-12;
        }
        out.push_back(c);
    }
    for (const auto &r : kAdd) {
        Cmd c;
        c.id = r.id;
        c.mnemonic = r.mnemonic;
        c.opcode = (uint16_t)(200 + std::stoi(std::string(r.id).substr(1))); // Annn -> 200 + nnn (ICD)
        c.type = r.type;
        c.param = !r.fixed;
        c.fixed = r.fixed ? r.lo : 0.0;
        c.lo = r.lo;
        c.hi = r.hi;
        c.allowed_set = false;
        c.var = r.var;
        c.elem = r.elem;
        if (std::string(r.mnemonic) == "DBCPATCH") c.side.push_back({"DBC_PATCH_PEND", 0, 1.0});
        out.push_back(c);
    }
    return out;
}

// A valid probe value for a parametric command: inside every range of the dictionary (the project limits of
// the App. D rows without a printed range all contain these probes).
double ValidProbe(const Cmd &c) {
    if (c.allowed_set) return 128.0;                      // SAnPER in {4, ..., 512}
    if (c.type == kL1) return 1.0;
    if (c.type == kR8) {  // a value with a non-zero low word, to exercise the second frame
        const double p8 = 1.0 + std::ldexp(1.0, -52);       // TTURN 0x3FF0000000000001
        return (p8 >= c.lo && p8 <= c.hi) ? p8 : std::nextafter((c.lo + c.hi) / 2.0, c.hi);
    }
    const double p = (c.type == kI4) ? 3.0 : 0.0625;
    if (p >= c.lo && p <= c.hi) return p;
    return (c.type == kR4) ? (c.lo + c.hi) / 2.0 : std::floor((c.lo + c.hi) / 2.0);
}

uint32_t F32Bits(float f) {
    uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
}
uint64_t F64Bits(double d) {
    uint64_t b;
    std::memcpy(&b, &d, 8);
    return b;
}
std::vector<uint8_t> Frame(uint16_t op, uint8_t seq, uint8_t type, uint32_t value) {
    return {(uint8_t)(op & 0xFF), (uint8_t)(op >> 8), seq, type, (uint8_t)(value & 0xFF), (uint8_t)((value >> 8) & 0xFF),
            (uint8_t)((value >> 16) & 0xFF), (uint8_t)(value >> 24)};
}
uint32_t Encode(WType t, double x) {
    switch (t) {
    case kByte:
    case kL1: return (uint32_t)x;
    case kI4: return (uint32_t)(int32_t)x;
    case kR4: return F32Bits((float)x);
    case kR8: break;
    }
    return 0;
}

struct Fixture {
    gro_cmd_t c;
    gro_cmd_vars_t v;
    Fixture() {
        std::memset(&c, 0xA5, sizeof c);
        std::memset(&v, 0, sizeof v);
        gro_cmd_init(&c);
        gro_cmd_vars_init(&v);
    }
    gro_cmd_status_t Send(const std::vector<uint8_t> &f) { return gro_cmd_apply(&c, &v, f.data(), f.size()); }
    // Sends the command with value x (both halves for R*8); returns the final status.
    gro_cmd_status_t SendValue(const Cmd &cmd, double x, uint8_t seq = 1) {
        if (!cmd.param) return Send(Frame(cmd.opcode, seq, (uint8_t)cmd.type, 0));
        if (cmd.type == kR8) {
            const uint64_t b = F64Bits(x);
            EXPECT_EQ(Send(Frame(cmd.opcode, seq, 5, (uint32_t)(b >> 32))), GRO_CMD_ST_PENDING);
            return Send(Frame(cmd.opcode, (uint8_t)(seq + 1), 6, (uint32_t)b));
        }
        return Send(Frame(cmd.opcode, seq, (uint8_t)cmd.type, Encode(cmd.type, x)));
    }
};

bool SameVars(const gro_cmd_vars_t &a, const gro_cmd_vars_t &b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(GroObcCmd, DictionarySizes) {  // GRO-D-R1: 187 App. D rows + the additions, opcodes as in the ICD
    EXPECT_EQ(sizeof(kAppD) / sizeof(kAppD[0]), 187u);
    EXPECT_EQ(GRO_CMD_N_APPD, 187u);
    EXPECT_EQ(GRO_CMD_N_ADD, sizeof(kAdd) / sizeof(kAdd[0]));
    for (const auto &c : AllCmds()) {
        const gro_cmd_desc_t *d = gro_cmd_desc(c.opcode);
        ASSERT_NE(d, nullptr) << c.id;
        EXPECT_STREQ(d->mnemonic, c.mnemonic.c_str()) << c.id;
        EXPECT_STREQ(d->dict_id, c.id.c_str());
    }
}

// GRO-D-R2, V-D-02: boot values = every "(default)" entry of the digest table, the listed value of the
// parametric rows, and the additions' boot values. NORPNT's "(default)" is the nominal mode, not a boot
// value: the OFS boots to SM with no ground request (ACADMDG = 0, digest 5.1).
TEST(GroObcCmd, BootDefaultsEqualTheDigest) {
    Fixture f;
    int checked = 0;
    for (const auto &r : kAppD) {
        const std::string mn = r.mnemonic;
        if (mn == "NORPNT") continue;
        Ref ref = Field(f.v, r.var, r.elem);
        if (r.is_default && !IsParamAppD(r)) {
            EXPECT_EQ(Get(ref), std::stod(r.value)) << r.id << " " << r.mnemonic;
            ++checked;
        } else if (IsParamAppD(r) && std::string(r.value).find("..") == std::string::npos) {
            EXPECT_NEAR(Get(ref), std::stod(r.value), 1e-7) << r.id << " " << r.mnemonic;  // listed value
            ++checked;
        }
    }
    // 66 digest rows say "(default)": 63 fixed rows + NORPNT + SC1THRES/SC2THRES (checked below). Listed
    // parametric values: AZBIAS, ELBIAS, B0, M0, CSLx 3, GREF 6, HGAZ, HGAEL, PM11 3, Q 4, TTURN, VG 3, VR 3,
    // WC 3 = 32.
    EXPECT_EQ(checked, 63 + 32);
    for (const auto &r : kAdd) {
        if (!r.fixed) {
            EXPECT_NEAR(Get(Field(f.v, r.var, r.elem)), r.boot, 1e-7) << r.id;
        }
    }
    // V-D-02 examples, typed in from digest 6.4
    EXPECT_TRUE(f.v.b1on);
    EXPECT_FALSE(f.v.b2on);
    EXPECT_FALSE(f.v.magon[1]);
    EXPECT_FALSE(f.v.oaten);
    EXPECT_EQ(f.v.itdrs, 0u);
    EXPECT_EQ(f.v.hn, 1u);
    EXPECT_EQ(f.v.selmag, 1);
    EXPECT_EQ(f.v.scthres[0], 0);
    EXPECT_EQ(f.v.scthres[1], 0);
    EXPECT_FLOAT_EQ(f.v.saper[0], 64.0f);
    EXPECT_FLOAT_EQ(f.v.saper[1], 64.0f);
    EXPECT_EQ(f.v.acadmdg, 0);                 // no ground mode request at boot
    EXPECT_FLOAT_EQ(f.v.actpulse, 0.256f);      // project decision: short pulse
    EXPECT_FLOAT_EQ(f.v.dinit[3], 1.0f);        // Q4 = 1
    EXPECT_TRUE(f.v.zwhoff[0] && f.v.zwhoff[3]); // TBD-16 decision
}

// GRO-D-R1, R3, R4, R6, V-D-01: every row, applied with a valid value, changes exactly its variable(s).
TEST(GroObcCmd, EveryRowChangesExactlyItsVariables) {
    for (const auto &c : AllCmds()) {
        Fixture f;
        const double x = c.param ? ValidProbe(c) : c.fixed;
        // make every expected write observable: put a different value there first
        Set(Field(f.v, c.var, c.elem), Other(Field(f.v, c.var, c.elem), x));
        for (const auto &s : c.side) Set(Field(f.v, s.var, s.elem), Other(Field(f.v, s.var, s.elem), s.value));
        gro_cmd_vars_t expect;
        std::memcpy(&expect, &f.v, sizeof expect);
        Set(Field(expect, c.var, c.elem), x);
        for (const auto &s : c.side) Set(Field(expect, s.var, s.elem), s.value);
        ASSERT_FALSE(SameVars(expect, f.v)) << c.id;
        const uint32_t acc0 = f.c.accepted;
        EXPECT_EQ(f.SendValue(c, x, 40), GRO_CMD_ST_ACCEPTED) << c.id << " " << c.mnemonic;
        EXPECT_TRUE(SameVars(expect, f.v)) << c.id << " " << c.mnemonic << " wrote something else";
        EXPECT_EQ(f.c.accepted, acc0 + 1u);
        EXPECT_EQ(f.c.rejected_total, 0u);
        EXPECT_EQ(f.c.ack.opcode, c.opcode);                       // GRO-D-R7
        EXPECT_EQ(f.c.ack.seq, c.type == kR8 && c.param ? 41u : 40u);
        EXPECT_EQ(f.c.ack.status, (uint8_t)GRO_CMD_ST_ACCEPTED);
        if (c.type == kR4 && c.param) {
            EXPECT_EQ(f.c.ack.value_bits, F32Bits((float)x)) << c.id;
        }
    }
}

// GRO-D-R4: every mode mnemonic writes ACADMDG with its digest 5.1 number (no ACADMD in the command path).
TEST(GroObcCmd, ModeCommandsWriteTheGroundRequest) {
    const std::map<std::string, int> modes = {{"STAND", 1}, {"NORPNT", 2}, {"NORMAN", 3}, {"SUNREF", 4}, {"SAFEH", 5},
                                              {"THRMAN", 6}, {"VELCON", 7}, {"THRCOM", 8}, {"ORBCON", 9}};
    int n = 0;
    for (const auto &c : AllCmds()) {
        auto it = modes.find(c.mnemonic);
        if (it == modes.end()) continue;
        Fixture f;
        EXPECT_EQ(f.SendValue(c, 0), GRO_CMD_ST_ACCEPTED);
        EXPECT_EQ(f.v.acadmdg, it->second) << c.mnemonic;
        ++n;
    }
    EXPECT_EQ(n, 9);
}

// GRO-D-R5, R6, V-D-03: out-of-range / not-allowed values are rejected and nothing changes (not even the
// side-effect variables of SAnNEG/SAnPOS/SAnINEN).
TEST(GroObcCmd, OutOfRangeRejectedWithNoChange) {
    for (const auto &c : AllCmds()) {
        std::vector<std::pair<double, gro_cmd_status_t>> bad;
        if (!c.param) {
            Fixture f;
            gro_cmd_vars_t before;
            std::memcpy(&before, &f.v, sizeof before);
            EXPECT_EQ(f.Send(Frame(c.opcode, 3, (uint8_t)c.type, 1u)), GRO_CMD_ST_RESERVED) << c.id;
            EXPECT_TRUE(SameVars(before, f.v)) << c.id;
            EXPECT_EQ(f.c.rejected[GRO_CMD_ST_RESERVED], 1u);
            continue;
        }
        if (c.allowed_set) {
            bad = {{48.0, GRO_CMD_ST_NOT_ALLOWED}, {2.0, GRO_CMD_ST_NOT_ALLOWED}, {1024.0, GRO_CMD_ST_NOT_ALLOWED},
                   {64.5, GRO_CMD_ST_NOT_ALLOWED}};
        } else if (c.type == kL1) {
            bad = {{2.0, GRO_CMD_ST_OUT_OF_RANGE}, {255.0, GRO_CMD_ST_OUT_OF_RANGE}};
        } else if (c.type == kI4) {
            bad = {{2147483647.0, GRO_CMD_ST_OUT_OF_RANGE}, {-2147483648.0, GRO_CMD_ST_OUT_OF_RANGE}};
            if (std::isfinite(c.lo)) bad.push_back({c.lo - 1.0, GRO_CMD_ST_OUT_OF_RANGE});
            if (std::isfinite(c.hi)) bad.push_back({c.hi + 1.0, GRO_CMD_ST_OUT_OF_RANGE});
        } else if (c.type == kR4) {
            bad = {{1e30, GRO_CMD_ST_OUT_OF_RANGE}, {-1e30, GRO_CMD_ST_OUT_OF_RANGE}};
            if (c.mnemonic == "DBCPATCH") bad.clear();  // any finite float32 is a valid patch value
            if (std::isfinite(c.lo) && c.lo > -1e30) bad.push_back({c.lo - 0.01, GRO_CMD_ST_OUT_OF_RANGE});
            if (std::isfinite(c.hi) && c.hi < 1e30) bad.push_back({c.hi + 0.01, GRO_CMD_ST_OUT_OF_RANGE});
        } else if (c.type == kR8) {
            bad = {{1e300, GRO_CMD_ST_OUT_OF_RANGE}, {-1e300, GRO_CMD_ST_OUT_OF_RANGE},
                   {std::nextafter(c.lo, -1e308), GRO_CMD_ST_OUT_OF_RANGE},  // one ulp outside each limit
                   {std::nextafter(c.hi, 1e308), GRO_CMD_ST_OUT_OF_RANGE}};
        }
        for (const auto &b : bad) {
            Fixture f;
            gro_cmd_vars_t before;
            std::memcpy(&before, &f.v, sizeof before);
            EXPECT_EQ(f.SendValue(c, b.first, 9), b.second) << c.id << " " << c.mnemonic << " = " << b.first;
            EXPECT_TRUE(SameVars(before, f.v)) << c.id << " changed on reject";
            EXPECT_EQ(f.c.accepted, 0u);
            EXPECT_EQ(f.c.rejected_total, 1u);
            EXPECT_EQ(f.c.rejected[b.second], 1u);
            EXPECT_EQ(f.c.ack.status, (uint8_t)b.second);
            EXPECT_EQ(f.c.last_reject_opcode, c.opcode);
        }
    }
}

// V-D-03 cases by name, values typed in from digest 6.4: SAMOVE = 1.8, SAPER = 48, SCTHRES = 4, mode 0 / 10.
TEST(GroObcCmd, VD03RangeCases) {
    Fixture f;
    gro_cmd_vars_t before;
    std::memcpy(&before, &f.v, sizeof before);
    EXPECT_EQ(f.Send(Frame(134, 1, 4, F32Bits(1.8f))), GRO_CMD_ST_OUT_OF_RANGE);   // SA1NEG
    EXPECT_EQ(f.Send(Frame(144, 2, 4, F32Bits(1.8f))), GRO_CMD_ST_OUT_OF_RANGE);   // SA2POS
    EXPECT_EQ(f.Send(Frame(135, 3, 4, F32Bits(48.0f))), GRO_CMD_ST_NOT_ALLOWED);   // SA1PER
    EXPECT_EQ(f.Send(Frame(148, 4, 3, 4u)), GRO_CMD_ST_OUT_OF_RANGE);              // SC1THRES
    EXPECT_EQ(f.Send(Frame(201, 5, 3, 0u)), GRO_CMD_ST_OUT_OF_RANGE);              // MODE 0
    EXPECT_EQ(f.Send(Frame(201, 6, 3, 10u)), GRO_CMD_ST_OUT_OF_RANGE);             // MODE 10
    EXPECT_TRUE(SameVars(before, f.v));
    EXPECT_EQ(f.c.rejected_total, 6u);
    // the range limits themselves are accepted (R*4 bounds compare in float32: 1.754f passes), SCTHRES = 3
    EXPECT_EQ(f.Send(Frame(134, 7, 4, F32Bits(1.754f))), GRO_CMD_ST_ACCEPTED);
    EXPECT_EQ(f.Send(Frame(134, 8, 4, F32Bits(0.0f))), GRO_CMD_ST_ACCEPTED);
    EXPECT_EQ(f.Send(Frame(148, 9, 3, 3u)), GRO_CMD_ST_ACCEPTED);
    EXPECT_EQ(f.v.scthres[0], 3);
    EXPECT_EQ(f.Send(Frame(135, 10, 4, F32Bits(512.0f))), GRO_CMD_ST_ACCEPTED);
    EXPECT_EQ(f.Send(Frame(201, 11, 3, 9u)), GRO_CMD_ST_ACCEPTED);
    EXPECT_EQ(f.Send(Frame(201, 12, 3, 1u)), GRO_CMD_ST_ACCEPTED);
    EXPECT_EQ(f.c.accepted, 6u);
}

// V-D-05 (frame level), V-D-06, GRO-D-R3: malformed frames are rejected, counted and change nothing.
TEST(GroObcCmd, MalformedFramesRejected) {
    Fixture f;
    gro_cmd_vars_t before;
    std::memcpy(&before, &f.v, sizeof before);
    for (uint16_t op : {0, 188, 199, 200, 300, 301, 999, 65535}) {  // unknown opcodes (V-D-06; last addition A099 = 299)
        EXPECT_EQ(f.Send(Frame(op, 1, 1, 0)), GRO_CMD_ST_UNKNOWN_OPCODE) << op;
    }
    EXPECT_EQ(f.c.rejected[GRO_CMD_ST_UNKNOWN_OPCODE], 8u);
    std::vector<uint8_t> fr = Frame(8, 2, 2, 0);  // B1ON, L*1
    EXPECT_EQ(gro_cmd_apply(&f.c, &f.v, fr.data(), 7), GRO_CMD_ST_BAD_LENGTH);
    EXPECT_EQ(gro_cmd_apply(&f.c, &f.v, fr.data(), 0), GRO_CMD_ST_BAD_LENGTH);
    uint8_t nine[9] = {8, 0, 2, 2, 0, 0, 0, 0, 0};
    EXPECT_EQ(gro_cmd_apply(&f.c, &f.v, nine, 9), GRO_CMD_ST_BAD_LENGTH);
    EXPECT_EQ(gro_cmd_apply(&f.c, &f.v, nullptr, 8), GRO_CMD_ST_BAD_LENGTH);
    EXPECT_EQ(f.c.rejected[GRO_CMD_ST_BAD_LENGTH], 4u);
    EXPECT_EQ(gro_cmd_apply(nullptr, &f.v, fr.data(), 8), GRO_CMD_ST_BAD_LENGTH);
    EXPECT_EQ(gro_cmd_apply(&f.c, nullptr, fr.data(), 8), GRO_CMD_ST_BAD_LENGTH);
    EXPECT_TRUE(SameVars(before, f.v));
    // wrong CMD_TYPE for every row (GRO-D-R3): every other code 0..7 is refused
    for (const auto &c : AllCmds()) {
        for (uint8_t t = 0; t <= 7; ++t) {
            if (t == (uint8_t)c.type) continue;
            if (c.type == kR8 && c.param && t == 6) continue;  // second half: SEQUENCE, tested below
            EXPECT_EQ(f.Send(Frame(c.opcode, 1, t, 0)), GRO_CMD_ST_WRONG_TYPE) << c.id << " type " << int(t);
        }
    }
    EXPECT_TRUE(SameVars(before, f.v));
    // NaN / Inf for every R*4 parametric row, Byte > 255
    const float qnan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    int n_r4 = 0;
    for (const auto &c : AllCmds()) {
        if (c.type != kR4 || !c.param) continue;
        for (float x : {qnan, inf, -inf}) EXPECT_EQ(f.Send(Frame(c.opcode, 1, 4, F32Bits(x))), GRO_CMD_ST_NOT_FINITE) << c.id;
        EXPECT_EQ(f.Send(Frame(c.opcode, 1, 4, 0x7F800001u)), GRO_CMD_ST_NOT_FINITE) << c.id;  // signalling NaN
        ++n_r4;
    }
    EXPECT_GT(n_r4, 40);
    EXPECT_TRUE(SameVars(before, f.v));
    const uint32_t ack0 = f.c.ack_count;
    EXPECT_EQ(f.c.frames, ack0);  // GRO-D-R7: one ack per frame (valid state pointers)
    EXPECT_EQ(f.c.accepted, 0u);
    EXPECT_EQ(f.c.rejected_total, f.c.frames);
}

// GRO-D-R3, V-D-05: R*8 TTURN in two frames; NaN, missing/foreign halves and sequence errors.
TEST(GroObcCmd, TturnTwoFrameSequence) {
    const uint16_t op = 163;
    auto hi = [&](double d) { return (uint32_t)(F64Bits(d) >> 32); };
    auto lo = [&](double d) { return (uint32_t)F64Bits(d); };
    {  // a second half alone
        Fixture f;
        EXPECT_EQ(f.Send(Frame(op, 5, 6, 0)), GRO_CMD_ST_SEQUENCE);
        EXPECT_EQ(f.v.tturn, 0.0);
    }
    {  // first half staged changes nothing; a wrong sequence number kills it
        Fixture f;
        const double t = 86400.0 * 12345.0 + 0.125;  // 1066608000.125 s, exact in double, not in float32
        EXPECT_EQ(f.Send(Frame(op, 5, 5, hi(t))), GRO_CMD_ST_PENDING);
        EXPECT_EQ(f.v.tturn, 0.0);
        EXPECT_EQ(f.c.rejected_total, 0u);
        EXPECT_EQ(f.c.ack.status, (uint8_t)GRO_CMD_ST_PENDING);
        EXPECT_EQ(f.Send(Frame(op, 7, 6, lo(t))), GRO_CMD_ST_SEQUENCE);
        EXPECT_EQ(f.v.tturn, 0.0);
        EXPECT_EQ(f.c.r8_aborted, 1u);
        // the right pair (seq wraps 255 -> 0) is accepted with every bit of the double
        EXPECT_EQ(f.Send(Frame(op, 255, 5, hi(t))), GRO_CMD_ST_PENDING);
        EXPECT_EQ(f.Send(Frame(op, 0, 6, lo(t))), GRO_CMD_ST_ACCEPTED);
        EXPECT_EQ(f.v.tturn, t);
        EXPECT_EQ(f.c.accepted, 1u);
    }
    {  // another command between the halves aborts the staged half (and is itself processed)
        Fixture f;
        EXPECT_EQ(f.Send(Frame(op, 1, 5, hi(100.5))), GRO_CMD_ST_PENDING);
        EXPECT_EQ(f.Send(Frame(9, 2, 2, 0)), GRO_CMD_ST_ACCEPTED);  // B2OFF
        EXPECT_EQ(f.Send(Frame(op, 2, 6, lo(100.5))), GRO_CMD_ST_SEQUENCE);
        EXPECT_EQ(f.v.tturn, 0.0);
        EXPECT_EQ(f.c.r8_aborted, 1u);
        // a malformed frame aborts it too
        EXPECT_EQ(f.Send(Frame(op, 3, 5, hi(100.5))), GRO_CMD_ST_PENDING);
        std::vector<uint8_t> shortf = {1, 0, 4};
        EXPECT_EQ(gro_cmd_apply(&f.c, &f.v, shortf.data(), shortf.size()), GRO_CMD_ST_BAD_LENGTH);
        EXPECT_EQ(f.Send(Frame(op, 4, 6, lo(100.5))), GRO_CMD_ST_SEQUENCE);
        EXPECT_EQ(f.c.r8_aborted, 2u);
        // a repeated first half replaces the staged one
        EXPECT_EQ(f.Send(Frame(op, 10, 5, hi(7.0))), GRO_CMD_ST_PENDING);
        EXPECT_EQ(f.Send(Frame(op, 20, 5, hi(100.5))), GRO_CMD_ST_PENDING);
        EXPECT_EQ(f.Send(Frame(op, 21, 6, lo(100.5))), GRO_CMD_ST_ACCEPTED);
        EXPECT_EQ(f.v.tturn, 100.5);
        EXPECT_EQ(f.c.r8_aborted, 3u);
    }
    {  // NaN / Inf / negative assembled doubles are rejected
        Fixture f;
        for (double d : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -5.0}) {
            EXPECT_EQ(f.Send(Frame(op, 1, 5, hi(d))), GRO_CMD_ST_PENDING);
            EXPECT_NE(f.Send(Frame(op, 2, 6, lo(d))), GRO_CMD_ST_ACCEPTED);
        }
        EXPECT_EQ(f.c.rejected[GRO_CMD_ST_NOT_FINITE], 2u);
        EXPECT_EQ(f.c.rejected[GRO_CMD_ST_OUT_OF_RANGE], 1u);
        EXPECT_EQ(f.v.tturn, 0.0);
        EXPECT_EQ(f.Send(Frame(op, 1, 4, F32Bits(5.0f))), GRO_CMD_ST_WRONG_TYPE);  // R*4 for TTURN
    }
}

// GRO-D-R6: a multi-variable command writes all or nothing, in one call.
TEST(GroObcCmd, MultiVariableAtomic) {
    Fixture f;
    f.v.modesa[1] = 0;
    EXPECT_EQ(f.Send(Frame(142, 1, 4, F32Bits(0.5f))), GRO_CMD_ST_ACCEPTED);  // SA2NEG 0.5 rad
    EXPECT_EQ(f.v.modesa[1], 3);
    EXPECT_FLOAT_EQ(f.v.samove[1], 0.5f);
    EXPECT_TRUE(f.v.sadir[1]);
    EXPECT_EQ(f.v.modesa[0], 0);  // array 1 untouched
    EXPECT_EQ(f.Send(Frame(141, 2, 3, 0)), GRO_CMD_ST_ACCEPTED);  // SA2INEN: MODESA(2) = 4, SAMOVE(2) = 0
    EXPECT_EQ(f.v.modesa[1], 4);
    EXPECT_FLOAT_EQ(f.v.samove[1], 0.0f);
    EXPECT_TRUE(f.v.sadir[1]);  // direction only set by NEG/POS
    EXPECT_EQ(f.Send(Frame(144, 3, 4, F32Bits(2.0f))), GRO_CMD_ST_OUT_OF_RANGE);  // SA2POS out of range
    EXPECT_EQ(f.v.modesa[1], 4);
    EXPECT_TRUE(f.v.sadir[1]);
}

// GRO-D-R7: acknowledgement record and per-reason counters.
TEST(GroObcCmd, AckAndCounters) {
    Fixture f;
    EXPECT_EQ(f.Send(Frame(135, 0x2A, 4, F32Bits(48.0f))), GRO_CMD_ST_NOT_ALLOWED);
    EXPECT_EQ(f.c.ack.opcode, 135u);
    EXPECT_EQ(f.c.ack.seq, 0x2Au);
    EXPECT_EQ(f.c.ack.status, 7u);
    EXPECT_EQ(f.c.ack.value_bits, 0x42800000u);  // SAPER(1) still 64.0 = 0x42800000
    EXPECT_EQ(f.c.ack_count, 1u);
    EXPECT_EQ(f.Send(Frame(6, 3, 3, 0xFFFFFFFFu)), GRO_CMD_ST_ACCEPTED);  // B0 = -1
    EXPECT_EQ(f.v.b0, -1);
    EXPECT_EQ(f.c.ack.value_bits, 0xFFFFFFFFu);
    EXPECT_EQ(f.c.ack_count, 2u);
    EXPECT_EQ(f.Send(Frame(7, 4, 2, 0)), GRO_CMD_ST_ACCEPTED);  // B1OFF
    EXPECT_EQ(f.c.ack.value_bits, 0u);
    EXPECT_EQ(f.c.accepted, 2u);
    EXPECT_EQ(f.c.rejected_total, 1u);
    EXPECT_EQ(f.c.rejected[GRO_CMD_ST_NOT_ALLOWED], 1u);
    EXPECT_EQ(f.c.last_reject_opcode, 135u);
    EXPECT_EQ(f.c.last_reject_status, 7u);
    f.c.accepted = 0xFFFFFFFFu;  // counters wrap, never trap
    EXPECT_EQ(f.Send(Frame(8, 5, 2, 0)), GRO_CMD_ST_ACCEPTED);
    EXPECT_EQ(f.c.accepted, 0u);
}

// The decoder agrees with the DBC: a frame packed by the generated ICD code (gro.dbc GND_CMD) is accepted.
TEST(GroObcCmd, IcdPackedFrameDecodes) {
    Fixture f;
    gro_icd_gnd_cmd_t m;
    std::memset(&m, 0, sizeof m);
    m.cmd_opcode = 143;  // SA2PER
    m.cmd_seq = 77;
    m.cmd_type = 4;
    m.cmd_value = F32Bits(256.0f);
    uint8_t buf[8];
    ASSERT_EQ(gro_icd_gnd_cmd_pack(buf, &m, sizeof buf), 8);
    EXPECT_EQ(gro_cmd_apply(&f.c, &f.v, buf, sizeof buf), GRO_CMD_ST_ACCEPTED);
    EXPECT_FLOAT_EQ(f.v.saper[1], 256.0f);
    gro_icd_obc_cmd_ack_t a;
    std::memset(&a, 0, sizeof a);
    a.ack_opcode = f.c.ack.opcode;
    a.ack_seq = f.c.ack.seq;
    a.ack_status = f.c.ack.status;
    a.ack_value = f.c.ack.value_bits;
    ASSERT_EQ(gro_icd_obc_cmd_ack_pack(buf, &a, sizeof buf), 8);
    const uint8_t want[8] = {143, 0, 77, 0, 0x00, 0x00, 0x80, 0x43};  // 256.0f = 0x43800000
    EXPECT_EQ(std::memcmp(buf, want, 8), 0);
}

// The transcription kAppD matches the digest F sec 5 table, when the digest is next to the checkout.
TEST(GroObcCmd, TranscriptionMatchesDigest) {
    std::ifstream in(std::string(PIL_SOURCE_DIR) + "/../shared/spec/F_sec5.2.4.6-5.2.5_appD.md");
    if (!in) GTEST_SKIP() << "digest F not present";
    std::string line;
    size_t i = 0;
    const std::regex row(R"(^\| (D\d{3}) \| ([A-Z0-9]+) \| ([^|]+) \| ([^|]+) \| ([^|]+) \| [^|]* \| ([^|]*) \|.*)");
    while (std::getline(in, line)) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        ASSERT_LT(i, 187u);
        const AppDRow &r = kAppD[i++];
        EXPECT_EQ(m[1].str(), r.id);
        EXPECT_EQ(m[2].str(), r.mnemonic);
        std::string val = m[5].str();
        val.erase(val.find_last_not_of(' ') + 1);
        if (val == "T") val = "1";
        if (val == "F") val = "0";
        EXPECT_EQ(val, r.value) << r.id;
        EXPECT_EQ(m[6].str().find("(default)") != std::string::npos, r.is_default) << r.id;
    }
    EXPECT_EQ(i, 187u);
}

}  // namespace
