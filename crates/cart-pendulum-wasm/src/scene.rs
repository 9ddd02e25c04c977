//! The report's animation frame (SPEC "The report's pictures"), drawn into a 2D canvas.

use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

const BACKGROUND: &str = "#ffffff";
const TRACK: &str = "#444444";
const CART_FILL: &str = "#9ec5e8";
const OUTLINE: &str = "#1f2d3d";
const WHEEL: &str = "#3a3a3a";
const BOB: &str = "#000000";
const ARROW: &str = "#d9480f";
/// Compare mode's run B: the page's plots draw it in this colour, dashed.
const GHOST: &str = "#9c36b5";
const SPRING: &str = "#495057";

/// Zig-zags in a drawn wall spring, whatever its length.
const SPRING_ZIGS: u32 = 14;

/// The arrow's length at the largest possible |f| (the amplitude A), in rod lengths: long enough to read, short
/// enough to stay inside the view's `l + d` margin beside the cart.
const ARROW_AT_MAX_FORCE: f64 = 0.9;

/// Sizes of the drawing, all from the rod length as in the report's drawing code (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneGeometry {
    /// Rod length `l`.
    pub l: f64,
    /// Cart height `H = l/4`.
    pub cart_height: f64,
    /// Cart width `W = 2.5 l/4`.
    pub cart_width: f64,
    /// Bob radius `r = 0.15 l/4`.
    pub bob_radius: f64,
    /// Wheel diameter and ground clearance `d = 0.5 l/4`.
    pub wheel_diameter: f64,
}

impl SceneGeometry {
    /// The report's proportions for rod length `l` (m).
    pub fn new(l: f64) -> Self {
        let quarter = l / 4.0;
        SceneGeometry {
            l,
            cart_height: quarter,
            cart_width: 2.5 * quarter,
            bob_radius: 0.15 * quarter,
            wheel_diameter: 0.5 * quarter,
        }
    }

    /// Height of the cart centre, which is also the hinge: `d + H/2`.
    pub fn pivot_height(&self) -> f64 {
        self.wheel_diameter + self.cart_height / 2.0
    }

    /// The bob's world position (m) for cart position `x` (m) and angle `theta` (rad).
    pub fn bob(&self, x: f64, theta: f64) -> (f64, f64) {
        (
            x + self.l * libm::sin(theta),
            self.pivot_height() - self.l * libm::cos(theta),
        )
    }

    /// The view `[left, right, bottom, top]` (m) that frames a run whose cart stays in
    /// `[x_min, x_max]`: wide enough for the rod at any angle at either end.
    pub fn view(&self, x_min: f64, x_max: f64) -> [f64; 4] {
        let margin = self.l + self.wheel_diameter;
        let centre = self.pivot_height();
        [
            x_min - margin,
            x_max + margin,
            centre - margin,
            centre + margin,
        ]
    }
}

/// World (m) → CSS pixels for one canvas size: equal scales on both axes, view centred.
#[derive(Clone, Copy, Debug)]
struct Viewport {
    scale: f64,
    world_centre: (f64, f64),
    pixel_centre: (f64, f64),
}

impl Viewport {
    fn point(&self, wx: f64, wy: f64) -> (f64, f64) {
        (
            self.pixel_centre.0 + (wx - self.world_centre.0) * self.scale,
            // Canvas y grows downward, world y upward.
            self.pixel_centre.1 - (wy - self.world_centre.1) * self.scale,
        )
    }
}

/// Which run a figure is: the page's run A, or compare mode's run B drawn over it.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Figure {
    Solid,
    Ghost,
}

/// A scene framed to one run: the rod length and the cart's range fix the view, the
/// largest |f| fixes the arrow's scale.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub struct Scene {
    geometry: SceneGeometry,
    x_min: f64,
    x_max: f64,
    force_max: f64,
}

/// Draws in CSS pixels under a `pixel_ratio` transform (1 for a nonsense ratio).
fn set_ratio(ctx: &CanvasRenderingContext2d, pixel_ratio: f64) {
    let ratio = if pixel_ratio.is_finite() && pixel_ratio > 0.0 {
        pixel_ratio
    } else {
        1.0
    };
    // Canvas calls only fail on non-finite numbers, which this module never passes on
    // purpose; a failed call just leaves that part undrawn.
    let _ = ctx.set_transform(ratio, 0.0, 0.0, ratio, 0.0, 0.0);
}

/// A canvas line-dash pattern (CSS px); empty for solid lines.
fn dash(pattern: &[f64]) -> JsValue {
    let array = js_sys::Array::new();
    for &v in pattern {
        array.push(&JsValue::from_f64(v));
    }
    array.into()
}

/// `v` if finite, else `fallback`: the scene accepts any number and never panics.
fn finite_or(v: f64, fallback: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        fallback
    }
}

#[wasm_bindgen]
impl Scene {
    /// A scene for rod length `l` (m), cart range `[xMin, xMax]` (m) and largest |f| (N).
    /// Non-finite or non-positive inputs fall back to harmless values instead of failing.
    #[wasm_bindgen(constructor)]
    pub fn new(l: f64, x_min: f64, x_max: f64, force_max: f64) -> Scene {
        let l = if l.is_finite() && l > 0.0 { l } else { 0.5 };
        let (a, b) = (finite_or(x_min, 0.0), finite_or(x_max, 0.0));
        Scene {
            geometry: SceneGeometry::new(l),
            x_min: a.min(b),
            x_max: a.max(b),
            force_max: finite_or(force_max.abs(), 0.0),
        }
    }

    /// Rod length (m).
    #[wasm_bindgen(getter)]
    pub fn l(&self) -> f64 {
        self.geometry.l
    }

    /// Leftmost cart position framed (m).
    #[wasm_bindgen(getter, js_name = xMin)]
    pub fn x_min(&self) -> f64 {
        self.x_min
    }

    /// Rightmost cart position framed (m).
    #[wasm_bindgen(getter, js_name = xMax)]
    pub fn x_max(&self) -> f64 {
        self.x_max
    }

    /// The |f| (N) drawn as the longest arrow; 0 draws no arrow.
    #[wasm_bindgen(getter, js_name = forceMax)]
    pub fn force_max(&self) -> f64 {
        self.force_max
    }

    /// CSS pixels per metre on a canvas of the given CSS size.
    #[wasm_bindgen(js_name = pixelsPerMetre)]
    pub fn pixels_per_metre(&self, css_width: f64, css_height: f64) -> f64 {
        self.viewport(css_width, css_height).scale
    }

    /// Any world point (m) in CSS pixels, `[px, py]`.
    #[wasm_bindgen(js_name = toPixel)]
    pub fn to_pixel(&self, css_width: f64, css_height: f64, wx: f64, wy: f64) -> Vec<f64> {
        let (px, py) = self.viewport(css_width, css_height).point(wx, wy);
        vec![px, py]
    }

    /// The bob's centre in CSS pixels, `[px, py]`, for cart position `x` and angle `theta`.
    #[wasm_bindgen(js_name = bobPixel)]
    pub fn bob_pixel(&self, css_width: f64, css_height: f64, x: f64, theta: f64) -> Vec<f64> {
        let (wx, wy) = self.geometry.bob(x, theta);
        self.to_pixel(css_width, css_height, wx, wy)
    }

    /// Draws one frame. `ctx` belongs to a canvas whose backing store is
    /// `cssWidth × pixelRatio` by `cssHeight × pixelRatio`; drawing happens in CSS pixels
    /// under a `pixelRatio` transform, so strokes land on device pixels and stay crisp.
    /// `spring` draws the wall spring (a run with `k_spring > 0`); omitted, there is none.
    // Flat numbers, not an object, because the page calls this every animation frame.
    #[allow(clippy::too_many_arguments)]
    pub fn draw(
        &self,
        ctx: &CanvasRenderingContext2d,
        css_width: f64,
        css_height: f64,
        pixel_ratio: f64,
        x: f64,
        theta: f64,
        force: f64,
        spring: Option<bool>,
    ) {
        set_ratio(ctx, pixel_ratio);
        ctx.set_fill_style_str(BACKGROUND);
        ctx.fill_rect(0.0, 0.0, css_width, css_height);

        let view = self.viewport(css_width, css_height);
        let x = finite_or(x, 0.0);
        let theta = finite_or(theta, 0.0);
        ctx.set_line_cap("round");
        ctx.set_line_join("round");

        // Track: the line y = 0 across the whole canvas.
        let (_, track_y) = view.point(0.0, 0.0);
        ctx.set_stroke_style_str(TRACK);
        ctx.set_line_width(2.0);
        ctx.begin_path();
        ctx.move_to(0.0, track_y);
        ctx.line_to(css_width, track_y);
        ctx.stroke();

        let spring = spring.unwrap_or(false);
        Scene::draw_figure(ctx, &view, &self.geometry, x, theta, Figure::Solid, spring);
        self.draw_force_arrow(ctx, &view, x, force);
    }

    /// Draws a second run's figure over a frame already drawn: compare mode's run B as a
    /// dashed purple ghost (outline cart, dashed rod, ring bob, labelled "B", its wall spring
    /// if `spring`), with its own rod length `l` (m) in this scene's framing. Same size
    /// arguments as [`Scene::draw`].
    #[wasm_bindgen(js_name = drawGhost)]
    #[allow(clippy::too_many_arguments)]
    pub fn draw_ghost(
        &self,
        ctx: &CanvasRenderingContext2d,
        css_width: f64,
        css_height: f64,
        pixel_ratio: f64,
        x: f64,
        theta: f64,
        l: f64,
        spring: Option<bool>,
    ) {
        set_ratio(ctx, pixel_ratio);
        let view = self.viewport(css_width, css_height);
        let g = self.geometry_for(l);
        let (x, theta) = (finite_or(x, 0.0), finite_or(theta, 0.0));
        let spring = spring.unwrap_or(false);
        Scene::draw_figure(ctx, &view, &g, x, theta, Figure::Ghost, spring);
    }
}

impl Scene {
    /// One run's figure, as run A (wheels, filled cart, black bob, hinge pin) or as the
    /// ghost of run B (dashed purple outline and rod, a ring for the bob, labelled "B").
    /// `g` is that run's geometry: B may have another rod length than the framing's.
    /// `spring` adds the wall spring, under the cart.
    fn draw_figure(
        ctx: &CanvasRenderingContext2d,
        view: &Viewport,
        g: &SceneGeometry,
        x: f64,
        theta: f64,
        style: Figure,
        spring: bool,
    ) {
        let ghost = style == Figure::Ghost;
        if spring {
            Scene::draw_spring(ctx, view, g, x, style);
        }
        let s = view.scale;
        let d = g.wheel_diameter;
        let line = if ghost { GHOST } else { OUTLINE };
        ctx.save();
        if ghost {
            ctx.set_global_alpha(0.85);
            let _ = ctx.set_line_dash(&dash(&[8.0, 6.0]));
        } else {
            // Wheels: diameter d, left edges at x − 2d and x + d, resting on the track.
            ctx.set_fill_style_str(WHEEL);
            for left in [x - 2.0 * d, x + d] {
                let (cx, cy) = view.point(left + d / 2.0, d / 2.0);
                ctx.begin_path();
                let _ = ctx.arc(cx, cy, (d / 2.0 * s).max(1.0), 0.0, core::f64::consts::TAU);
                ctx.fill();
            }
        }

        // Cart: W × H centred at (x, d + H/2), so its bottom sits on the wheels' tops.
        let (left, top) = view.point(x - g.cart_width / 2.0, d + g.cart_height);
        if !ghost {
            ctx.set_fill_style_str(CART_FILL);
            ctx.fill_rect(left, top, g.cart_width * s, g.cart_height * s);
        }
        ctx.set_stroke_style_str(line);
        ctx.set_line_width(if ghost { 3.0 } else { 2.0 });
        ctx.stroke_rect(left, top, g.cart_width * s, g.cart_height * s);

        // Rod from the cart centre (the hinge) to the bob.
        let (pivot_x, pivot_y) = view.point(x, g.pivot_height());
        let (bob_wx, bob_wy) = g.bob(x, theta);
        let (bob_x, bob_y) = view.point(bob_wx, bob_wy);
        ctx.set_stroke_style_str(if ghost { GHOST } else { OUTLINE });
        ctx.set_line_width(3.0);
        ctx.begin_path();
        ctx.move_to(pivot_x, pivot_y);
        ctx.line_to(bob_x, bob_y);
        ctx.stroke();

        ctx.begin_path();
        if ghost {
            // A ring, so A's black bob still shows through where the two overlap.
            let _ = ctx.set_line_dash(&dash(&[]));
            let _ = ctx.arc(
                bob_x,
                bob_y,
                (g.bob_radius * s).max(5.0),
                0.0,
                core::f64::consts::TAU,
            );
            ctx.stroke();
            ctx.set_global_alpha(1.0);
            ctx.set_fill_style_str(GHOST);
            ctx.set_font("bold 16px system-ui, sans-serif");
            let _ = ctx.fill_text("B", left + g.cart_width * s + 4.0, top - 2.0);
        } else {
            // A filled black disc, never smaller than a few pixels on a wide view.
            ctx.set_fill_style_str(BOB);
            let _ = ctx.arc(
                bob_x,
                bob_y,
                (g.bob_radius * s).max(3.0),
                0.0,
                core::f64::consts::TAU,
            );
            ctx.fill();
            // Hinge pin, so the rod visibly starts at the cart centre.
            ctx.set_fill_style_str(OUTLINE);
            ctx.begin_path();
            let _ = ctx.arc(pivot_x, pivot_y, 3.0, 0.0, core::f64::consts::TAU);
            ctx.fill();
        }
        ctx.restore();
    }

    /// A wall spring (a zig-zag) from the canvas's left edge to the left side of the cart at
    /// `x` (m), at the cart's centre height; nothing when that side is off the left edge.
    fn draw_spring(
        ctx: &CanvasRenderingContext2d,
        view: &Viewport,
        g: &SceneGeometry,
        x: f64,
        style: Figure,
    ) {
        let (end_x, y) = view.point(x - g.cart_width / 2.0, g.pivot_height());
        if end_x <= 4.0 {
            return;
        }
        let amplitude = (g.cart_height * view.scale / 4.0).max(3.0);
        let pitch = end_x / f64::from(2 * SPRING_ZIGS);
        ctx.save();
        if style == Figure::Ghost {
            ctx.set_stroke_style_str(GHOST);
            ctx.set_global_alpha(0.85);
        } else {
            ctx.set_stroke_style_str(SPRING);
        }
        ctx.set_line_width(2.0);
        ctx.begin_path();
        ctx.move_to(0.0, y);
        for k in 1..2 * SPRING_ZIGS {
            let side = if k % 2 == 1 { -1.0 } else { 1.0 };
            ctx.line_to(f64::from(k) * pitch, y + side * amplitude);
        }
        ctx.line_to(end_x, y);
        ctx.stroke();
        ctx.restore();
    }

    /// Another run's geometry (rod length `l`, m) in this framing; this scene's for a bad `l`.
    fn geometry_for(&self, l: f64) -> SceneGeometry {
        if l.is_finite() && l > 0.0 {
            SceneGeometry::new(l)
        } else {
            self.geometry
        }
    }

    fn viewport(&self, css_width: f64, css_height: f64) -> Viewport {
        let [left, right, bottom, top] = self.geometry.view(self.x_min, self.x_max);
        let (w, h) = (finite_or(css_width, 0.0), finite_or(css_height, 0.0));
        // The span is at least 2(l + d) > 0, so the division is safe.
        let scale = (w / (right - left)).min(h / (top - bottom)).max(0.0);
        Viewport {
            scale,
            world_centre: ((left + right) / 2.0, (bottom + top) / 2.0),
            pixel_centre: (w / 2.0, h / 2.0),
        }
    }

    /// The applied force as an arrow from the cart centre: direction = sign of `force`,
    /// length ∝ |force|, reaching [`ARROW_AT_MAX_FORCE`] rod lengths at the run's max.
    fn draw_force_arrow(
        &self,
        ctx: &CanvasRenderingContext2d,
        view: &Viewport,
        x: f64,
        force: f64,
    ) {
        if self.force_max <= 0.0 || !force.is_finite() || force == 0.0 {
            return;
        }
        let g = &self.geometry;
        let length = ARROW_AT_MAX_FORCE * g.l * (force / self.force_max).clamp(-1.0, 1.0);
        let (x0, y) = view.point(x, g.pivot_height());
        let (x1, _) = view.point(x + length, g.pivot_height());
        let span = x1 - x0;
        if span.abs() < 1.0 {
            return;
        }
        let head = span.abs().min(12.0) * span.signum();
        ctx.set_stroke_style_str(ARROW);
        ctx.set_fill_style_str(ARROW);
        ctx.set_line_width(4.0);
        ctx.begin_path();
        ctx.move_to(x0, y);
        ctx.line_to(x1 - head, y);
        ctx.stroke();
        ctx.begin_path();
        ctx.move_to(x1, y);
        ctx.line_to(x1 - head, y - 7.0);
        ctx.line_to(x1 - head, y + 7.0);
        ctx.close_path();
        ctx.fill();
    }

    /// The bob's centre in CSS pixels, for Rust callers and tests.
    pub fn bob_pixel_xy(&self, css_width: f64, css_height: f64, x: f64, theta: f64) -> (f64, f64) {
        let (wx, wy) = self.geometry.bob(x, theta);
        self.viewport(css_width, css_height).point(wx, wy)
    }

    /// The drawing sizes this scene uses.
    pub fn geometry(&self) -> SceneGeometry {
        self.geometry
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometry_uses_the_reports_proportions_of_the_rod_length() {
        let g = SceneGeometry::new(0.5);
        assert_eq!(g.cart_height, 0.125);
        assert_eq!(g.cart_width, 0.3125);
        assert_eq!(g.bob_radius, 0.01875);
        assert_eq!(g.wheel_diameter, 0.0625);
        assert_eq!(g.pivot_height(), 0.0625 + 0.0625);
    }

    #[test]
    fn the_bob_hangs_a_rod_length_below_the_hinge_and_swings_right_for_positive_theta() {
        let g = SceneGeometry::new(0.5);
        let (x, y) = g.bob(1.0, 0.0);
        assert_eq!((x, y), (1.0, g.pivot_height() - 0.5));
        let (x, y) = g.bob(1.0, core::f64::consts::FRAC_PI_2);
        assert!((x - 1.5).abs() < 1e-15 && (y - g.pivot_height()).abs() < 1e-15);
    }

    #[test]
    fn the_view_adds_l_plus_d_around_the_cart_range_and_the_hinge_height() {
        let g = SceneGeometry::new(0.5);
        let [left, right, bottom, top] = g.view(-1.0, 2.0);
        let m = 0.5 + 0.0625;
        assert_eq!((left, right), (-1.0 - m, 2.0 + m));
        assert_eq!((bottom, top), (g.pivot_height() - m, g.pivot_height() + m));
    }

    #[test]
    fn the_view_is_centred_at_equal_scales_whichever_axis_limits_it() {
        let scene = Scene::new(0.5, 0.0, 10.0, 2.0);
        // Wide run on a 2:1 canvas: width limits the scale; the view centre is the canvas centre.
        let s = scene.pixels_per_metre(800.0, 400.0);
        assert!((s - 800.0 / (10.0 + 2.0 * 0.5625)).abs() < 1e-9);
        let centre = scene.to_pixel(800.0, 400.0, 5.0, scene.geometry().pivot_height());
        assert!((centre[0] - 400.0).abs() < 1e-9 && (centre[1] - 200.0).abs() < 1e-9);
        // A still cart on the same canvas: height limits it.
        let still = Scene::new(0.5, 0.0, 0.0, 0.0);
        assert!((still.pixels_per_metre(800.0, 400.0) - 400.0 / 1.125).abs() < 1e-9);
    }

    #[test]
    fn nonsense_scene_inputs_fall_back_instead_of_producing_nan_geometry() {
        let scene = Scene::new(f64::NAN, f64::INFINITY, 3.0, f64::NAN);
        assert_eq!(scene.l(), 0.5);
        assert_eq!((scene.x_min(), scene.x_max()), (0.0, 3.0));
        assert_eq!(scene.force_max(), 0.0);
        assert_eq!(scene.pixels_per_metre(f64::NAN, -1.0), 0.0);
    }
}
