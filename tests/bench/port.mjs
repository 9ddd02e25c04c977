// A plain-JavaScript port of the core's report's Euler and RK4, doing the same work as
// `Simulator.run`: the same formulas (Cramer's rule with the closed-form det M), the same
// divergence checks (bounds every sample, energy every 64), the same Float64Array of rows
// t, x, θ, ẋ, θ̇. It exists only so the benchmark can time wasm against JS in one page.

const LIMIT = 1e6;
const ENERGY_CHECK_EVERY = 64;
const ENERGY_MARGIN = 10;

/** Runs `config` (the JS API's field names, SI units) and returns rows as the binding does. */
export function runPort(config) {
  const { m1, m2, l, g, b_cart, b_pivot, amplitude, frequency, phase, waveform, dt, duration } = config;
  const integrator = config.integrator;
  const steps = Math.round(duration / dt);
  const out = new Float64Array((steps + 1) * 5);
  const omega = 2 * Math.PI * frequency;
  const force = waveform === "cos"
    ? (t) => (amplitude === 0 ? 0 : amplitude * Math.cos(omega * t + phase))
    : (t) => (amplitude === 0 ? 0 : amplitude * Math.sin(omega * t + phase));
  // Accelerations into acc[0], acc[1]; allocation-free like the Rust loop.
  const acc = new Float64Array(2);
  const accel = (t, x, th, xd, thd) => {
    const c = Math.cos(th), s = Math.sin(th);
    const coupling = m2 * l * c;
    const m22 = m2 * l * l;
    const r0 = force(t) - b_cart * xd + m2 * l * s * thd * thd;
    const r1 = -b_pivot * thd - m2 * g * l * s;
    const det = m22 * (m1 + m2 * s * s);
    acc[0] = (m22 * r0 - coupling * r1) / det;
    acc[1] = ((m1 + m2) * r1 - coupling * r0) / det;
  };
  const energy = (th, xd, thd) => {
    const half = Math.sin(0.5 * th);
    return 0.5 * ((m1 + m2) * xd * xd + 2 * m2 * l * Math.cos(th) * xd * thd + m2 * l * l * thd * thd)
      + m2 * g * l * 2 * half * half;
  };
  let x = config.x0, th = config.theta0, xd = config.xdot0, thd = config.thetadot0;
  const base = energy(th, xd, thd) + 2 * m2 * g * l + 1e-9;
  let workBound = 0;
  out[0] = 0; out[1] = x; out[2] = th; out[3] = xd; out[4] = thd;
  let written = 1;
  for (let i = 1; i <= steps; i++) {
    const t0 = (i - 1) * dt;
    if (integrator === "seed-euler") {
      accel(t0, x, th, xd, thd);
      const a0 = acc[0], a1 = acc[1];
      x = x + xd * dt + a0 * 0.5 * (dt * dt);
      th = th + thd * dt + a1 * 0.5 * (dt * dt);
      xd = xd + a0 * dt;
      thd = thd + a1 * dt;
    } else {
      const h = 0.5 * dt;
      accel(t0, x, th, xd, thd);
      const k1a = acc[0], k1b = acc[1];
      accel(t0 + h, x + xd * h, th + thd * h, xd + k1a * h, thd + k1b * h);
      const k2a = acc[0], k2b = acc[1];
      const x2d = xd + k1a * h, th2d = thd + k1b * h;
      accel(t0 + h, x + x2d * h, th + th2d * h, xd + k2a * h, thd + k2b * h);
      const k3a = acc[0], k3b = acc[1];
      const x3d = xd + k2a * h, th3d = thd + k2b * h;
      accel(t0 + dt, x + x3d * dt, th + th3d * dt, xd + k3a * dt, thd + k3b * dt);
      const k4a = acc[0], k4b = acc[1];
      const x4d = xd + k3a * dt, th4d = thd + k3b * dt;
      const w = dt / 6;
      x += (xd + 2 * x2d + 2 * x3d + x4d) * w;
      th += (thd + 2 * th2d + 2 * th3d + th4d) * w;
      xd += (k1a + 2 * k2a + 2 * k3a + k4a) * w;
      thd += (k1b + 2 * k2b + 2 * k3b + k4b) * w;
    }
    if (!(Math.abs(x) <= LIMIT && Math.abs(th) <= LIMIT && Math.abs(xd) <= LIMIT && Math.abs(thd) <= LIMIT)) break;
    if (i % ENERGY_CHECK_EVERY === 0) {
      workBound += amplitude * Math.abs(xd) * ENERGY_CHECK_EVERY * dt;
      if (energy(th, xd, thd) > ENERGY_MARGIN * (base + workBound)) break;
    }
    const o = i * 5;
    out[o] = i * dt; out[o + 1] = x; out[o + 2] = th; out[o + 3] = xd; out[o + 4] = thd;
    written++;
  }
  return written === steps + 1 ? out : out.subarray(0, written * 5);
}
