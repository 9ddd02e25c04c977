// The view in the link, as optional keys: `speed` (playback speed), `follow=1` ("Follow the
// cart") and `t` (the playback time, s). Written only when they differ from the page's start,
// so a link without them opens as before.
import { registerPermalinkPart } from './permalink.js';
import { parseNumber } from './number-input.js';

const KEYS = ['speed', 'follow', 't'];

/** A URL value shown in a note: quoted and cut short. */
const quoted = (value) => `“${value.length > 40 ? `${value.slice(0, 40)}…` : value}”`;

/**
 * Adds the view to the link. `view`: `speeds` (the speed menu's values, as strings),
 * `speed()`/`setSpeed(text)`, `follow()`/`setFollow(on)`, `time()`/`seek(t_s)` and
 * `lastTime()` (the run's end, s).
 */
export function registerViewPart(view) {
  registerPermalinkPart({
    owns: (key) => KEYS.includes(key),
    write() {
      const out = {};
      if (view.speed() !== '1') out.speed = view.speed();
      if (view.follow()) out.follow = '1';
      if (view.time() > 0) out.t = String(view.time());
      return out;
    },
    read(values, note) {
      if (values.speed !== undefined) {
        if (view.speeds.includes(values.speed)) view.setSpeed(values.speed);
        else note(`speed: ${quoted(values.speed)} is not one of ${view.speeds.join(', ')}, so the speed is 1×.`);
      }
      if (values.follow !== undefined) {
        if (values.follow === '1' || values.follow === '0') view.setFollow(values.follow === '1');
        else note(`follow: ${quoted(values.follow)} is not 1 or 0, so the view is the whole run.`);
      }
      if (values.t !== undefined) {
        const t = parseNumber(values.t);
        if (t !== null && t >= 0 && t <= view.lastTime()) view.seek(t);
        else note(`t: ${quoted(values.t)} is not a time within this run (0 to ${view.lastTime()} s), so playback starts at 0.`);
      }
    },
  });
}
