//! Line plots in SVG and PNG (the `plotters` crate).
//!
//! A [`Figure`] is one or more [`Panel`]s side by side, each with axis labels,
//! a legend and any number of [`Series`]. The coordinates are `f64`: they are
//! pixel positions for drawing, converted from the exact or MPFR results at
//! the last step, never used to compute a reported number.
//!
//! Text is laid out with the DejaVu Sans font embedded in the binary (the
//! `dejavu` crate) through plotters' pure-Rust `ab_glyph` renderer, so PNGs
//! have readable labels on a machine without any system fonts or fontconfig.
//!
//! The figure types are always available; drawing them ([`Figure::to_svg`],
//! [`Figure::write`]) needs the `plot` feature (on by default).

#[cfg(feature = "plot")]
use crate::error::{AmdmError, Result};
#[cfg(feature = "plot")]
use crate::report::files::OutputFile;
#[cfg(feature = "plot")]
use plotters::coord::Shift;
#[cfg(feature = "plot")]
use plotters::prelude::*;
#[cfg(feature = "plot")]
use std::path::Path;
#[cfg(feature = "plot")]
use std::sync::Once;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// Circles at the points, no line.
    Markers,
}

/// One labelled curve or set of points.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text; an empty label leaves the series out of the legend, and a
    /// series without points gives a legend entry only.
    pub label: String,
    /// Drawing coordinates (x, y).
    pub points: Vec<(f64, f64)>,
    /// Line, dashed line or markers.
    pub style: Style,
    /// Index into the colour cycle (series that belong together share one).
    pub colour: usize,
}

/// One set of axes.
#[derive(Clone, Debug, Default)]
pub struct Panel {
    /// Caption above the axes.
    pub title: String,
    /// Axis descriptions, with units.
    pub x_label: String,
    /// See `x_label`.
    pub y_label: String,
    /// The curves, drawn in order.
    pub series: Vec<Series>,
    /// Logarithmic y axis (non-positive points are left out).
    pub log_y: bool,
    /// Fixed x range; by default the data's range.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; by default the data's range with a margin.
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes.
    pub legend: Legend,
    /// Label only the integer ticks of the x axis (mode numbers).
    pub integer_x: bool,
}

/// Legend placement.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Legend {
    /// Top right corner (the default).
    #[default]
    UpperRight,
    /// Top left corner.
    UpperLeft,
    /// Bottom right corner.
    LowerRight,
    /// Bottom left corner.
    LowerLeft,
}

/// A figure: a title and panels side by side.
#[derive(Clone, Debug, Default)]
pub struct Figure {
    /// Title above all panels (empty: none).
    pub title: String,
    /// The panels, left to right.
    pub panels: Vec<Panel>,
    /// Size in pixels (SVG user units).
    pub size: (u32, u32),
}

/// Output formats for figures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics (text left to the viewer's sans-serif font).
    Svg,
    /// PNG, text rendered with the embedded DejaVu Sans.
    Png,
}

#[cfg(feature = "plot")]
/// Okabe–Ito colours (distinguishable with the common colour-vision
/// deficiencies), then black.
const COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

#[cfg(feature = "plot")]
const FONT: &str = "sans-serif";

#[cfg(feature = "plot")]
fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are DejaVu Sans, a valid TrueType font; registration
        // cannot fail for it.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
        let _ = plotters::style::register_font(FONT, FontStyle::Italic, dejavu::sans::oblique());
        let _ = plotters::style::register_font(FONT, FontStyle::Oblique, dejavu::sans::oblique());
    });
}

#[cfg(feature = "plot")]
fn draw_error(e: impl std::fmt::Display) -> AmdmError {
    AmdmError::Drawing {
        message: format!("cannot draw the figure: {e}"),
    }
}

#[cfg(feature = "plot")]
fn data_range(panel: &Panel) -> ((f64, f64), (f64, f64)) {
    let pts = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite() && (!panel.log_y || *y > 0.0));
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !x0.is_finite() {
        (x0, x1, y0, y1) = (0.0, 1.0, 1.0, 10.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    let x = panel.x_range.unwrap_or((x0, x1));
    // room for the legend above (or below) the data, one line per entry
    let entries = panel.series.iter().filter(|s| !s.label.is_empty()).count() as f64;
    let upper = matches!(panel.legend, Legend::UpperLeft | Legend::UpperRight);
    let room = 0.06 + 0.07 * entries;
    let y = panel.y_range.unwrap_or(if panel.log_y {
        let span = (y1 / y0).log10().max(1.0);
        let f = 10f64.powf(span * room);
        if upper { (y0 / 2.0, y1 * f) } else { (y0 / f, y1 * 2.0) }
    } else {
        let span = (y1 - y0).max(1e-12);
        let (lo, hi) = if upper { (0.06, room) } else { (room, 0.06) };
        (y0 - span * lo, y1 + span * hi)
    });
    (x, y)
}

/// A short tick label: integers without a decimal point, others with at
/// most four significant decimals.
#[cfg(feature = "plot")]
fn tick(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 * v.abs().max(1.0) {
        format!("{}", v.round() as i64)
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// A tick label on a log axis: 1e-5 rather than 9.999999e-6.
#[cfg(feature = "plot")]
fn log_tick(v: f64) -> String {
    if v <= 0.0 {
        return String::new();
    }
    let e = v.log10().floor();
    let m = v / 10f64.powf(e);
    let (m, e) = if m > 9.9999 { (1.0, e + 1.0) } else { (m, e) };
    if (m - m.round()).abs() < 1e-4 && (0.0..6.0).contains(&e) {
        // 1, 20, 300, … in full
        format!("{}", (m.round() * 10f64.powf(e)) as i64)
    } else if (m - m.round()).abs() < 1e-4 {
        if m.round() == 1.0 {
            format!("1e{}", e as i64)
        } else {
            format!("{}e{}", m.round() as i64, e as i64)
        }
    } else {
        format!("{m:.1}e{}", e as i64)
    }
}

#[cfg(feature = "plot")]
fn legend_position(l: Legend) -> SeriesLabelPosition {
    match l {
        Legend::UpperRight => SeriesLabelPosition::UpperRight,
        Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
        Legend::LowerRight => SeriesLabelPosition::LowerRight,
        Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
    }
}

#[cfg(feature = "plot")]
/// Draw one panel; the body is the same for linear and log y axes, only the
/// coordinate type differs, hence a macro rather than a generic function.
macro_rules! draw_panel {
    ($area:expr, $panel:expr, $xr:expr, $yr:expr, $yfmt:expr) => {{
        let panel: &Panel = $panel;
        let mut chart = ChartBuilder::on($area)
            .caption(&panel.title, (FONT, 22))
            .margin(14)
            .x_label_area_size(52)
            .y_label_area_size(78)
            .build_cartesian_2d($xr, $yr)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc(&panel.x_label)
            .y_desc(&panel.y_label)
            .x_label_formatter(&|x: &f64| {
                if panel.integer_x && (x - x.round()).abs() > 1e-9 {
                    String::new()
                } else {
                    tick(*x)
                }
            })
            .y_label_formatter(&|y: &f64| $yfmt(*y))
            .axis_desc_style((FONT, 18))
            .label_style((FONT, 15))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(200, 200, 200))
            .draw()
            .map_err(draw_error)?;
        for s in &panel.series {
            let colour = COLOURS[s.colour % COLOURS.len()];
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!panel.log_y || *y > 0.0))
                .collect();
            let style = ShapeStyle::from(&colour).stroke_width(2);
            match s.style {
                Style::Line => {
                    let a = chart.draw_series(LineSeries::new(pts, style)).map_err(draw_error)?;
                    if !s.label.is_empty() {
                        a.label(s.label.as_str())
                            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
                    }
                }
                Style::Dashed => {
                    let a = chart
                        .draw_series(DashedLineSeries::new(pts, 8, 5, style))
                        .map_err(draw_error)?;
                    if !s.label.is_empty() {
                        a.label(s.label.as_str()).legend(move |(x, y)| {
                            EmptyElement::at((x, y))
                                + PathElement::new(vec![(0, 0), (9, 0)], style)
                                + PathElement::new(vec![(15, 0), (24, 0)], style)
                        });
                    }
                }
                Style::Markers => {
                    let filled = ShapeStyle::from(&colour).filled();
                    let a = chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 4, filled)))
                        .map_err(draw_error)?;
                    if !s.label.is_empty() {
                        a.label(s.label.as_str())
                            .legend(move |(x, y)| Circle::new((x + 12, y), 4, filled));
                    }
                }
            }
        }
        chart
            .configure_series_labels()
            .position(legend_position(panel.legend))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(120, 120, 120))
            .label_font((FONT, 15))
            .draw()
            .map_err(draw_error)?;
    }};
}

#[cfg(feature = "plot")]
fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, fig: &Figure) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(draw_error)?;
    let body = if fig.title.is_empty() {
        root.clone()
    } else {
        root.titled(&fig.title, (FONT, 26)).map_err(draw_error)?
    };
    let areas = body.split_evenly((1, fig.panels.len().max(1)));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        let ((x0, x1), (y0, y1)) = data_range(panel);
        if panel.log_y {
            draw_panel!(area, panel, x0..x1, (y0..y1).log_scale(), log_tick);
        } else {
            draw_panel!(area, panel, x0..x1, y0..y1, tick);
        }
    }
    root.present().map_err(draw_error)?;
    Ok(())
}

#[cfg(feature = "plot")]
impl Figure {
    fn pixels(&self) -> (u32, u32) {
        if self.size.0 == 0 {
            (900 * self.panels.len().max(1) as u32, 620)
        } else {
            self.size
        }
    }

    /// The figure as an SVG document.
    ///
    /// ```
    /// use amdm::report::plot::{Figure, Panel, Series, Style};
    /// let fig = Figure {
    ///     title: "test".into(),
    ///     panels: vec![Panel {
    ///         title: "a line".into(),
    ///         x_label: "η".into(),
    ///         y_label: "φ̄".into(),
    ///         series: vec![Series { label: "mode 1".into(), points: vec![(0.0, 1.0), (1.0, -1.0)], style: Style::Line, colour: 0 }],
    ///         ..Default::default()
    ///     }],
    ///     size: (400, 300),
    /// };
    /// let svg = fig.to_svg().unwrap();
    /// assert!(svg.starts_with("<svg") && svg.contains("mode 1"));
    /// ```
    pub fn to_svg(&self) -> Result<String> {
        register_fonts();
        let mut s = String::new();
        {
            let root = SVGBackend::with_string(&mut s, self.pixels()).into_drawing_area();
            draw(root, self)?;
        }
        Ok(s)
    }

    /// The figure as a PNG file, encoded in memory (so the bytes can be
    /// written to any target, and the format never depends on a file name).
    pub fn to_png(&self) -> Result<Vec<u8>> {
        use image::ImageEncoder;
        register_fonts();
        let (w, h) = self.pixels();
        let mut rgb = vec![0u8; w as usize * h as usize * 3];
        {
            let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
            draw(root, self)?;
        }
        let mut png = Vec::new();
        image::codecs::png::PngEncoder::new(&mut png)
            .write_image(&rgb, w, h, image::ColorType::Rgb8)
            .map_err(draw_error)?;
        Ok(png)
    }

    /// The figure's file in `format`.
    pub fn to_bytes(&self, format: ImageFormat) -> Result<Vec<u8>> {
        match format {
            ImageFormat::Svg => self.to_svg().map(String::into_bytes),
            ImageFormat::Png => self.to_png(),
        }
    }

    /// Write the figure to `path` in `format` (see
    /// [`crate::report::files`] for how the file is replaced).
    pub fn write(&self, path: &Path, format: ImageFormat) -> Result<()> {
        let out = OutputFile::check(path)?;
        out.write(&self.to_bytes(format)?)
    }
}
