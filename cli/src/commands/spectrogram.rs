//! `rotorlab spectrogram`: STFT spectrogram, order lines and order tracking of one channel of
//! a run CSV, written as a labelled PNG and/or CSV tables. [`render_png`] is the reusable
//! image writer (also for `rotorlab simulate ... --spectrogram CHANNEL --png out.png`).

use clap::{Args, ValueEnum};
use plotters::prelude::*;
use rotorlab::signal::{
    Campbell, Detrend, OrderLine, Scaling, SignalError, Spectrogram, Stft, StftConfig, Window,
    order_lines, sample_rate_from_times,
};
use std::fmt;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Largest relative deviation of a time step from the mean step accepted as uniform sampling.
pub const TIME_TOLERANCE: f64 = 1e-3;

const CSV_HELP: &str = "\
INPUT: a CSV whose header names the columns; the first column is `time` (s, uniformly spaced),
the others are channels (any unit; the speed channel in rad/s).

OUTPUT CSV (--csv), values in the --scaling unit (dB with --db):
  --csv-format long   one row per cell:    time_s,frequency_hz,value
  --csv-format wide   one row per column:  time_s,<f0>,<f1>,...   (header holds the bin
                      frequencies in Hz)
ORDER CSV (--orders-csv): time_s,speed_rad_s, then order_<k>_hz,order_<k>_amplitude per order;
  amplitudes by synchronous demodulation in the rotor angle (signal units), empty above Nyquist.
CAMPBELL CSV (--campbell-csv): speed_rad_s,frequency_hz,value, peak hold over --campbell-rows
  equal speed intervals.

EXAMPLE:
  rotorlab spectrogram run.csv --channel fuselage_ay --window hann --length 1024 --overlap 0.99 \\
      --orders 1,4 --speed-channel rotor_speed --png spec.png --csv spec.csv";

/// Detrending of each frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DetrendArg {
    /// Leave frames as they are.
    None,
    /// Subtract each frame's mean.
    Mean,
    /// Subtract each frame's least-squares line.
    Linear,
}

/// Spectrum scaling.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ScalingArg {
    /// One-sided amplitude: a sinusoid of amplitude A reads A (signal units).
    Magnitude,
    /// One-sided power spectral density, unit²/Hz.
    Psd,
}

/// Layout of the spectrogram CSV.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CsvFormat {
    /// time_s,frequency_hz,value: one row per cell.
    Long,
    /// time_s,<f0>,<f1>,...: one row per spectrogram column.
    Wide,
}

/// Arguments of `rotorlab spectrogram`.
#[derive(Args, Debug)]
#[command(after_long_help = CSV_HELP, after_help = CSV_HELP)]
pub struct SpectrogramArgs {
    /// Run CSV: first column `time` (s), one column per channel, names in the header.
    pub input: PathBuf,
    /// Channel to analyze (a header name).
    #[arg(long)]
    pub channel: String,
    /// Window: rect, hann, hamming, blackman, flattop, kaiser:BETA.
    #[arg(long, default_value = "hann")]
    pub window: String,
    /// Window length, samples (>= 1, at most the record length).
    #[arg(long, default_value_t = 1024)]
    pub length: usize,
    /// Overlap of successive windows, 0 <= overlap < 1 (hop = round(length·(1 − overlap))).
    #[arg(long, default_value_t = 0.99, allow_negative_numbers = true)]
    pub overlap: f64,
    /// Hop between frame starts, samples (>= 1); overrides --overlap.
    #[arg(long)]
    pub hop: Option<usize>,
    /// DFT length for zero-padding, samples (>= length); default the window length.
    #[arg(long)]
    pub fft_length: Option<usize>,
    /// Trend removed from each frame before windowing.
    #[arg(long, value_enum, default_value = "mean")]
    pub detrend: DetrendArg,
    /// Spectrum scaling (the image always shows it in dB).
    #[arg(long, value_enum, default_value = "magnitude")]
    pub scaling: ScalingArg,
    /// Orders (per rev) to draw and track, comma separated, e.g. 1,4,10.5.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub orders: Vec<f64>,
    /// Rotor-speed channel, rad/s (required by --orders, --orders-csv and --campbell-csv).
    #[arg(long)]
    pub speed_channel: Option<String>,
    /// Write the spectrogram image (PNG) here.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Write the spectrogram table (CSV) here.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Layout of --csv.
    #[arg(long, value_enum, default_value = "long")]
    pub csv_format: CsvFormat,
    /// Write --csv values in dB (20 log10 magnitude, 10 log10 PSD).
    #[arg(long)]
    pub db: bool,
    /// Write the order tracks (frequency and amplitude per order and column) here.
    #[arg(long)]
    pub orders_csv: Option<PathBuf>,
    /// Write the Campbell (waterfall) table here.
    #[arg(long)]
    pub campbell_csv: Option<PathBuf>,
    /// Speed intervals (rows) of the Campbell table (>= 1).
    #[arg(long, default_value_t = 50)]
    pub campbell_rows: usize,
    /// Colour range of the image below its maximum, dB (> 0).
    #[arg(long, default_value_t = 80.0)]
    pub dynamic_range: f64,
    /// Highest frequency shown in the image, Hz (> 0; default Nyquist).
    #[arg(long)]
    pub max_frequency: Option<f64>,
    /// Top of the image's colour range, dB (default the largest value). Fix it to compare
    /// runs: an auto-ranged image of a near-silent signal shows its roundoff as lines.
    #[arg(long, allow_negative_numbers = true)]
    pub db_max: Option<f64>,
}

/// Everything that can go wrong in `rotorlab spectrogram`; each names the value and what is
/// allowed.
#[derive(Debug)]
pub enum SpectrogramError {
    /// The input could not be read.
    Io {
        /// File involved.
        path: PathBuf,
        /// What the system said.
        message: String,
    },
    /// The input has no header or no data rows.
    EmptyFile {
        /// The file.
        path: PathBuf,
    },
    /// The first column is not `time`.
    NoTimeColumn {
        /// The first header found.
        found: String,
    },
    /// A requested channel is not in the header.
    UnknownChannel {
        /// The name asked for.
        name: String,
        /// The channels the file has.
        available: Vec<String>,
    },
    /// A cell is not a number.
    BadNumber {
        /// 1-based line in the file.
        line: usize,
        /// Column name.
        column: String,
        /// The text found.
        text: String,
    },
    /// An option is out of range.
    BadOption {
        /// Option name.
        name: &'static str,
        /// The value given.
        value: String,
        /// Allowed values.
        allowed: &'static str,
    },
    /// The signal analysis rejected its input.
    Signal(SignalError),
    /// The image could not be drawn or saved.
    Render(String),
}

impl fmt::Display for SpectrogramError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpectrogramError::Io { path, message } => {
                write!(f, "cannot use {}: {message}", path.display())
            }
            SpectrogramError::EmptyFile { path } => write!(
                f,
                "{} is empty: a header `time,CHANNEL...` and at least 2 data rows are required",
                path.display()
            ),
            SpectrogramError::NoTimeColumn { found } => write!(
                f,
                "first column is `{found}`: the first column must be `time` (s)"
            ),
            SpectrogramError::UnknownChannel { name, available } => write!(
                f,
                "unknown channel `{name}`: available channels are {}",
                available.join(", ")
            ),
            SpectrogramError::BadNumber { line, column, text } => {
                write!(
                    f,
                    "line {line}, column `{column}`: `{text}` is not a number"
                )
            }
            SpectrogramError::BadOption {
                name,
                value,
                allowed,
            } => write!(f, "{name} = {value} is out of range: allowed {allowed}"),
            SpectrogramError::Signal(e) => write!(f, "{e}"),
            SpectrogramError::Render(m) => write!(f, "cannot draw the image: {m}"),
        }
    }
}

impl std::error::Error for SpectrogramError {}

impl From<SignalError> for SpectrogramError {
    fn from(e: SignalError) -> Self {
        SpectrogramError::Signal(e)
    }
}

/// A run CSV: the time column and the named channels.
#[derive(Clone, Debug)]
pub struct RunTable {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// Channel names, in file order (time excluded).
    pub names: Vec<String>,
    /// Channel values, `columns[i]` for `names[i]`.
    pub columns: Vec<Vec<f64>>,
}

impl RunTable {
    /// Reads a run CSV (first column `time`).
    pub fn read(path: &Path) -> Result<RunTable, SpectrogramError> {
        let io = |e: &dyn fmt::Display| SpectrogramError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        };
        let file = File::open(path).map_err(|e| io(&e))?;
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(std::io::BufReader::new(file));
        let headers: Vec<String> = reader
            .headers()
            .map_err(|e| io(&e))?
            .iter()
            .map(str::to_string)
            .collect();
        if headers.is_empty() || headers.iter().all(String::is_empty) {
            return Err(SpectrogramError::EmptyFile {
                path: path.to_path_buf(),
            });
        }
        let first = headers[0].to_ascii_lowercase();
        let is_time = first == "time"
            || first
                .strip_prefix("time")
                .is_some_and(|rest| rest.starts_with(|c: char| !c.is_ascii_alphanumeric()));
        if !is_time {
            return Err(SpectrogramError::NoTimeColumn {
                found: headers[0].clone(),
            });
        }
        let mut time = Vec::new();
        let mut columns = vec![Vec::new(); headers.len() - 1];
        for (i, record) in reader.records().enumerate() {
            let record = record.map_err(|e| io(&e))?;
            let line = i + 2;
            for (c, name) in headers.iter().enumerate() {
                let text = record.get(c).unwrap_or("");
                let value: f64 = text.parse().map_err(|_| SpectrogramError::BadNumber {
                    line,
                    column: name.clone(),
                    text: text.to_string(),
                })?;
                if c == 0 {
                    time.push(value);
                } else {
                    columns[c - 1].push(value);
                }
            }
        }
        if time.len() < 2 {
            return Err(SpectrogramError::EmptyFile {
                path: path.to_path_buf(),
            });
        }
        Ok(RunTable {
            time,
            names: headers[1..].to_vec(),
            columns,
        })
    }

    /// The values of channel `name`.
    pub fn channel(&self, name: &str) -> Result<&[f64], SpectrogramError> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
            .ok_or_else(|| SpectrogramError::UnknownChannel {
                name: name.to_string(),
                available: self.names.clone(),
            })
    }
}

/// Options of [`render_png_with`].
#[derive(Clone, Debug)]
pub struct PngOptions {
    /// Image size, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Title above the plot.
    pub title: String,
    /// Colour range below the maximum, dB (> 0).
    pub dynamic_range_db: f64,
    /// Highest frequency shown, Hz (None: the whole spectrum).
    pub max_frequency: Option<f64>,
    /// Top of the colour range, dB (None: the largest value).
    pub db_max: Option<f64>,
}

impl Default for PngOptions {
    fn default() -> Self {
        PngOptions {
            width: 1200,
            height: 700,
            title: "Spectrogram".into(),
            dynamic_range_db: 80.0,
            max_frequency: None,
            db_max: None,
        }
    }
}

/// Viridis color at `u` in [0, 1] (clamped): the core's colour map, the same as the page's.
pub fn viridis(u: f64) -> RGBColor {
    let [r, g, b] = rotorlab::signal::colormap::viridis(u);
    RGBColor(r, g, b)
}

/// Colors of successive order lines (chosen to stand out on viridis).
const LINE_COLORS: [RGBColor; 5] = [
    RGBColor(255, 60, 60),
    RGBColor(255, 255, 255),
    RGBColor(255, 150, 0),
    RGBColor(255, 0, 255),
    RGBColor(0, 230, 255),
];

/// Writes `spectrogram` as a PNG at `path` with [`PngOptions::default`]: time (s) across,
/// frequency (Hz) up, viridis colors in dB with a colour bar, and `orders` drawn over it.
#[allow(
    dead_code,
    reason = "library entry point for `rotorlab simulate --spectrogram`, which is written separately"
)]
pub fn render_png(
    spectrogram: &Spectrogram,
    orders: &[OrderLine],
    path: &Path,
) -> Result<(), SpectrogramError> {
    render_png_with(spectrogram, orders, path, &PngOptions::default())
}

/// Writes `spectrogram` as a labelled PNG at `path` (see [`render_png`]) with `options`.
/// Each pixel shows the largest value of the cells it covers, so narrow lines survive when
/// there are more columns than pixels.
pub fn render_png_with(
    spectrogram: &Spectrogram,
    orders: &[OrderLine],
    path: &Path,
    options: &PngOptions,
) -> Result<(), SpectrogramError> {
    if !(options.dynamic_range_db.is_finite() && options.dynamic_range_db > 0.0) {
        return Err(SpectrogramError::BadOption {
            name: "dynamic range",
            value: options.dynamic_range_db.to_string(),
            allowed: "finite and > 0 dB",
        });
    }
    if spectrogram.n_columns() == 0 || spectrogram.n_frequencies() < 2 {
        return Err(SpectrogramError::Render(
            "the spectrogram has no columns or fewer than 2 bins".into(),
        ));
    }
    let db = spectrogram.to_db();
    let f_last = *db.frequencies().last().expect("at least 2 bins");
    let f_max = match options.max_frequency {
        Some(f) if f.is_finite() && f > 0.0 => f.min(f_last),
        Some(f) => {
            return Err(SpectrogramError::BadOption {
                name: "max frequency",
                value: f.to_string(),
                allowed: "finite and > 0 Hz",
            });
        }
        None => f_last,
    };
    let v_max = match options.db_max {
        Some(v) if v.is_finite() => v,
        Some(v) => {
            return Err(SpectrogramError::BadOption {
                name: "db max",
                value: v.to_string(),
                allowed: "finite (dB)",
            });
        }
        None => db.range().expect("non-empty").1,
    };
    let v_min = v_max - options.dynamic_range_db;
    let times = db.times();
    let (t0, t1) = (times[0], times[times.len() - 1]);
    let t1 = if t1 > t0 { t1 } else { t0 + 1e-3 };
    let render = |e: &dyn fmt::Display| SpectrogramError::Render(e.to_string());

    let root = BitMapBackend::new(path, (options.width, options.height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| render(&e))?;
    let (main, bar) = root.split_horizontally(options.width.saturating_sub(150));
    let mut chart = ChartBuilder::on(&main)
        .caption(&options.title, ("sans-serif", 24))
        .margin(12)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t1, 0.0..f_max)
        .map_err(|e| render(&e))?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let (w, h) = ((xr.end - xr.start).max(1), (yr.end - yr.start).max(1));
    let nc = db.n_columns();
    let df = db.bin_width();
    // Column (time) range and bin (frequency) range covered by each pixel.
    let col_range = |px: i32| {
        let a = (px as f64 / w as f64 * nc as f64).floor() as usize;
        let b = (((px + 1) as f64 / w as f64 * nc as f64).ceil() as usize).clamp(a + 1, nc);
        (a.min(nc - 1), b)
    };
    let nf = db.n_frequencies();
    let bin_range = |py: i32| {
        let f_hi = f_max * (1.0 - py as f64 / h as f64);
        let f_lo = f_max * (1.0 - (py + 1) as f64 / h as f64);
        let a = ((f_lo / df).round() as usize).min(nf - 1);
        let b = ((f_hi / df).round() as usize).clamp(a, nf - 1) + 1;
        (a, b)
    };
    let bins: Vec<(usize, usize)> = (0..h).map(bin_range).collect();
    for px in 0..w {
        let (c0, c1) = col_range(px);
        for (py, &(k0, k1)) in bins.iter().enumerate() {
            let mut v = f64::NEG_INFINITY;
            for j in c0..c1 {
                let column = db.column(j).expect("j < n_columns");
                for &x in &column[k0..k1] {
                    v = v.max(x);
                }
            }
            let color = viridis((v - v_min) / (v_max - v_min));
            root.draw_pixel((xr.start + px, yr.start + py as i32), &color)
                .map_err(|e| render(&e))?;
        }
    }
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("time (s)")
        .y_desc("frequency (Hz)")
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()
        .map_err(|e| render(&e))?;
    for (i, line) in orders.iter().enumerate() {
        let color = LINE_COLORS[i % LINE_COLORS.len()];
        let points = line
            .times
            .iter()
            .zip(&line.frequencies)
            .filter(|(_, f)| **f <= f_max)
            .map(|(&t, &f)| (t, f));
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(1)))
            .map_err(|e| render(&e))?
            .label(format!("{}/rev", line.order))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], color.stroke_width(1)));
    }
    if !orders.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(BLACK.mix(0.6))
            .border_style(WHITE)
            .label_font(("sans-serif", 16).into_font().color(&WHITE))
            .draw()
            .map_err(|e| render(&e))?;
    }

    let mut colorbar = ChartBuilder::on(&bar)
        .margin_top(48)
        .margin_bottom(62)
        .margin_right(10)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..1.0, v_min..v_max)
        .map_err(|e| render(&e))?;
    let (bxr, byr) = colorbar.plotting_area().get_pixel_range();
    let bh = (byr.end - byr.start).max(1);
    for py in 0..bh {
        let color = viridis(1.0 - (py as f64 + 0.5) / bh as f64);
        for px in bxr.clone() {
            root.draw_pixel((px, byr.start + py), &color)
                .map_err(|e| render(&e))?;
        }
    }
    colorbar
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(db.scaling().unit_label())
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()
        .map_err(|e| render(&e))?;
    root.present().map_err(|e| render(&e))?;
    Ok(())
}

fn create(path: &Path) -> Result<BufWriter<File>, SpectrogramError> {
    File::create(path)
        .map(BufWriter::new)
        .map_err(|e| SpectrogramError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
}

fn write_err(path: &Path) -> impl Fn(std::io::Error) -> SpectrogramError + '_ {
    move |e| SpectrogramError::Io {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Writes the spectrogram table in `format` (see the command's --help).
pub fn write_csv(
    spectrogram: &Spectrogram,
    format: CsvFormat,
    path: &Path,
) -> Result<(), SpectrogramError> {
    let mut out = create(path)?;
    let e = write_err(path);
    match format {
        CsvFormat::Long => {
            writeln!(out, "time_s,frequency_hz,value").map_err(&e)?;
            for (j, t) in spectrogram.times().iter().enumerate() {
                let column = spectrogram.column(j).expect("j < n_columns");
                for (f, v) in spectrogram.frequencies().iter().zip(column) {
                    writeln!(out, "{t},{f},{v}").map_err(&e)?;
                }
            }
        }
        CsvFormat::Wide => {
            write!(out, "time_s").map_err(&e)?;
            for f in spectrogram.frequencies() {
                write!(out, ",{f}").map_err(&e)?;
            }
            writeln!(out).map_err(&e)?;
            for (j, t) in spectrogram.times().iter().enumerate() {
                write!(out, "{t}").map_err(&e)?;
                for v in spectrogram.column(j).expect("j < n_columns") {
                    write!(out, ",{v}").map_err(&e)?;
                }
                writeln!(out).map_err(&e)?;
            }
        }
    }
    out.flush().map_err(&e)
}

/// Builds the STFT configuration from the command's options.
pub fn config_from_args(
    args: &SpectrogramArgs,
    sample_rate: f64,
) -> Result<StftConfig, SpectrogramError> {
    let window = Window::parse(&args.window)?;
    let base = StftConfig::new(window, args.length, sample_rate);
    let config = match args.hop {
        Some(hop) => base.with_hop(hop),
        None => base.with_overlap(args.overlap)?,
    };
    let detrend = match args.detrend {
        DetrendArg::None => Detrend::None,
        DetrendArg::Mean => Detrend::Mean,
        DetrendArg::Linear => Detrend::Linear,
    };
    let scaling = match args.scaling {
        ScalingArg::Magnitude => Scaling::Magnitude,
        ScalingArg::Psd => Scaling::Psd,
    };
    let config = config
        .with_fft_length(args.fft_length.unwrap_or(args.length))
        .with_detrend(detrend)
        .with_scaling(scaling);
    config.validate()?;
    Ok(config)
}

/// Runs `rotorlab spectrogram`.
pub fn run(args: &SpectrogramArgs) -> Result<(), String> {
    execute(args).map_err(|e| e.to_string())
}

fn execute(args: &SpectrogramArgs) -> Result<(), SpectrogramError> {
    for order in &args.orders {
        if !(order.is_finite() && *order > 0.0) {
            return Err(SpectrogramError::BadOption {
                name: "order",
                value: order.to_string(),
                allowed: "finite and > 0 (per rev)",
            });
        }
    }
    if args.campbell_rows == 0 {
        return Err(SpectrogramError::BadOption {
            name: "campbell rows",
            value: "0".into(),
            allowed: ">= 1",
        });
    }
    let needs_speed =
        !args.orders.is_empty() || args.orders_csv.is_some() || args.campbell_csv.is_some();
    if needs_speed && args.speed_channel.is_none() {
        return Err(SpectrogramError::BadOption {
            name: "speed channel",
            value: "(none)".into(),
            allowed: "a channel name given with --speed-channel when --orders, --orders-csv or --campbell-csv is used",
        });
    }
    let table = RunTable::read(&args.input)?;
    let signal = table.channel(&args.channel)?;
    let speed = match &args.speed_channel {
        Some(name) => Some(table.channel(name)?),
        None => None,
    };
    let sample_rate = sample_rate_from_times(&table.time, TIME_TOLERANCE)?;
    let config = config_from_args(args, sample_rate)?;
    let mut stft = Stft::new(config)?;
    let spectrogram = stft.spectrogram(signal, table.time[0])?;
    let column_speeds = match speed {
        Some(s) => Some(stft.frame_means(s)?),
        None => None,
    };
    let orders = match &column_speeds {
        Some(speeds) => order_lines(spectrogram.times(), speeds, &args.orders)?,
        None => Vec::new(),
    };
    println!(
        "{}: {} samples at {sample_rate} Hz; {} window of {} samples, hop {}, DFT {}; {} columns x {} bins ({:.4} Hz)",
        args.channel,
        signal.len(),
        config.window.name(),
        config.length,
        config.hop,
        config.fft_length,
        spectrogram.n_columns(),
        spectrogram.n_frequencies(),
        spectrogram.bin_width()
    );
    if let Some(path) = &args.png {
        let options = PngOptions {
            title: format!(
                "{} ({} {}, hop {})",
                args.channel,
                config.window.name(),
                config.length,
                config.hop
            ),
            dynamic_range_db: args.dynamic_range,
            max_frequency: args.max_frequency,
            db_max: args.db_max,
            ..PngOptions::default()
        };
        render_png_with(&spectrogram, &orders, path, &options)?;
        println!("wrote {}", path.display());
    }
    if let Some(path) = &args.csv {
        let table = if args.db {
            spectrogram.to_db()
        } else {
            spectrogram.clone()
        };
        write_csv(&table, args.csv_format, path)?;
        println!("wrote {}", path.display());
    }
    if let (Some(path), Some(speed)) = (&args.orders_csv, speed) {
        write_order_tracks(&mut stft, signal, speed, &args.orders, table.time[0], path)?;
        println!("wrote {}", path.display());
    }
    if let (Some(path), Some(speeds)) = (&args.campbell_csv, &column_speeds) {
        let campbell = Campbell::from_spectrogram(&spectrogram, speeds, args.campbell_rows)?;
        let mut out = create(path)?;
        let e = write_err(path);
        writeln!(out, "speed_rad_s,frequency_hz,value").map_err(&e)?;
        for (i, s) in campbell.speeds.iter().enumerate() {
            let row = campbell.row(i).expect("i < rows");
            for (f, v) in campbell.frequencies.iter().zip(row) {
                writeln!(out, "{s},{f},{v}").map_err(&e)?;
            }
        }
        out.flush().map_err(&e)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn write_order_tracks(
    stft: &mut Stft,
    signal: &[f64],
    speed: &[f64],
    orders: &[f64],
    start_time: f64,
    path: &Path,
) -> Result<(), SpectrogramError> {
    let tracks = orders
        .iter()
        .map(|&k| stft.track_order(signal, speed, k, start_time))
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = create(path)?;
    let e = write_err(path);
    write!(out, "time_s,speed_rad_s").map_err(&e)?;
    for k in orders {
        write!(out, ",order_{k}_hz,order_{k}_amplitude").map_err(&e)?;
    }
    writeln!(out).map_err(&e)?;
    let Some(first) = tracks.first() else {
        return out.flush().map_err(&e);
    };
    for j in 0..first.times.len() {
        write!(out, "{},{}", first.times[j], first.speeds[j]).map_err(&e)?;
        for track in &tracks {
            match track.amplitudes[j] {
                Some(a) => write!(out, ",{},{a}", track.frequencies[j]),
                None => write!(out, ",{},", track.frequencies[j]),
            }
            .map_err(&e)?;
        }
        writeln!(out).map_err(&e)?;
    }
    out.flush().map_err(&e)
}
