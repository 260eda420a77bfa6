#pragma once
/// @file
/// TOML cases: the same Case as a card deck, with named fields under their 1974 names.
///
/// ```toml
/// title = "54-FT. DROGUE DEPLOYMENT"   # COM
/// units = "english"                    # OMETRC: "english" (ft, slug, lbf) | "metric" (m, kg, N)
/// OPPRIN = true                        # optional, default false; OPPLOT likewise
/// [forebody]        WT IXB IYB IZB [IXYB IXZB IYZB] S D [XBAR YBAR ZBAR] A [B C] [OPOS]
/// [forebody.aero]   OPSYM OPDA PPHIE AALPFE AALPME AAM CCA CCN CCLM [CCY CCLL CCLN]
///                   CLLP CLMQ CLNR | PPHIDE AALPDE AAMD CCLLP CCLMQ CCLNR
/// [decelerator]     LS NS DP WTC WTL OPAM [AMAX1 AMAX2 DSX1 DSX2 AMAY1 AMAY2 DSY1 DSY2]
/// [decelerator.aero] AALPPE AAMP CCAP CCNP CCMP
/// [tether]          LTO DLTO (NT CCRIT PS PT EPL EPT | KS CS [NT])
/// [inflation]       OPSP (TR0…TR3 SPR0…SPR3 PCT01…PCT03 POROS | TTIP SSP)
/// [control]         OPDT (DT1 | GLOAD FSULT AERATO) TO DTP1 TTT HHH EPSI ETA1
/// [initial]         X Y Z V GAME CHIE PSIE THEE PHIE OMXBE OMYBE OMZBE
///                   PSIPE THEPE PSIPDE THEPDE VP GAMPE CHIPE (the last 7 with a decelerator)
/// ```
///
/// One unit system per file, as in a deck (OMETRC): every value is in that system's unit for
/// its dimension, angles in degrees. Per-field unit strings were not adopted: a case is
/// written in one system by its author, a deck round trip needs exactly one, and the writer
/// prints each field's unit as a comment instead.
///
/// Beyond a deck, a TOML case may omit [decelerator] (a single body; then no [tether],
/// [inflation] or decelerator initial state), omit [forebody.aero] or [decelerator.aero]
/// (no aerodynamic load), and give the tether as a constant spring KS [lbf/ft | N/m] and
/// damper CS [lbf·s/ft | N·s/m] (the effective spring between the confluence points, like the
/// 1974 output KS) instead of the load–strain arrays.
///
/// A TOML case may also give either body directly (mass, inertia tensor, c.g., attachment and
/// its own initial state: core/io/toml_bodies.h) and choose the gravity law in [environment]
/// (core/io/toml_gravity.h).
///
/// Tables: axes are arrays of their used entries (strictly increasing). A forebody table
/// (CCA …) is inline as [Mach k][roll i][α j], the deck's read order, or a string: a CSV
/// file, path relative to the TOML file, one row per (Mach k, roll i) pair, Mach-major, of
/// the α values; lines starting with '#' are comments. The path stays inside the TOML file's
/// folder and names a regular file (TomlReadOptions lifts this). A decelerator table (CCAP …) is
/// [α j][Mach i], inline or CSV (one row per α). Load–strain arrays have 8 entries; TTIP and
/// SSP 2 to 16 (zero-padded to 16).
///
/// Every key is checked: unknown keys, keys an option switches off, missing keys, wrong
/// types, non-finite numbers, non-physical values and ill-shaped tables throw InputError
/// naming the key (e.g. "forebody.WT") and the value.

#include <string>
#include <string_view>
#include <vector>

#include "core/models/case.h"

namespace drogue::core::io {

/// How a TOML case may name its CSV table files (core/io/input_file.h).
struct TomlReadOptions {
  /// Also accept absolute paths, paths out of the case's folder and non-regular files
  /// (--allow-any-table-path). The size cap stays.
  bool allow_any_table_path = false;
};

/// Reads a TOML case file (at most kMaxInputFileBytes).
models::Case ReadTomlFile(const std::string& path, const TomlReadOptions& options = {});

/// Parses TOML text. CSV table paths are resolved against `base_dir`; `source` (a file name)
/// prefixes error messages. The text is screened first (core/io/toml_screen.h).
models::Case ParseTomlCase(std::string_view text, const std::string& base_dir,
                   const std::string& source = "", const TomlReadOptions& options = {});

/// How WriteTomlCase lays tables out.
struct TomlWriteOptions {
  /// Empty: every table inline. Otherwise the forebody 3-D tables go to CSV files in this
  /// directory, given relative to the TOML file (e.g. "tables").
  std::string table_dir;
  /// Prefix of the CSV file names ("sample_" → tables/sample_CCA.csv).
  std::string table_prefix;
};

/// A CSV file the writer produced: its path relative to the TOML file, and its text.
struct CsvFile {
  std::string relative_path;
  std::string text;
};

/// The TOML text of a case and the CSV files it refers to.
struct TomlOutput {
  std::string toml;
  std::vector<CsvFile> csv_files;
};

/// Writes a case in its own unit system (Case::units).
TomlOutput WriteTomlCase(const models::Case& c, const TomlWriteOptions& options = {});

}  // namespace drogue::core::io
