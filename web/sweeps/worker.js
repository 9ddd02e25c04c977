// Module worker for the sweeps (regime map, frequency response): runs the cells the page
// sends through the lab module the page uses too, and posts each job's rows back.
import init, { sweepCells } from '../pkg-lab/cart_pendulum_lab.js';
import { computeCells } from './cells.js';

const ready = init();

self.onmessage = async ({ data }) => {
  const { job, config, axes, cells } = data;
  try {
    await ready;
    const rows = computeCells(sweepCells, config, axes, cells);
    self.postMessage({ job, cells, rows }, [rows.buffer]);
  } catch (error) {
    self.postMessage({ job, error: String(error?.message ?? error) });
  }
};
