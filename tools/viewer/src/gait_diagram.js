// The gait diagram under the timeline: a row per leg (per plan when several
// are shown), filled where the leg is in contact, with a cursor at the time.
// Clicking or dragging on it moves the time. The rows are drawn once; the
// cursor is an element of its own, moved without redrawing them.
import { legColor } from './plan_data.js';

const ROW = 11; // [px] height of one leg's row
const GAP = 5; // [px] between two plans' rows
const LABEL = 64; // [px] width of the leg names on the left

export class GaitDiagram {
  constructor(canvas, cursor, plans, start, end, onScrub) {
    this.canvas = canvas;
    this.cursor = cursor;
    this.plans = plans;
    this.start = start;
    this.end = end;
    this.time = start;
    const rows = plans.reduce((sum, plan) => sum + plan.k, 0);
    this.height = rows * ROW + (plans.length - 1) * GAP + 4;
    canvas.style.height = `${this.height}px`;
    cursor.style.height = `${this.height}px`;
    let dragging = false;
    const scrub = (event) => {
      const rect = canvas.getBoundingClientRect();
      const share = (event.clientX - rect.left - LABEL) / Math.max(rect.width - LABEL, 1);
      onScrub(this.start + Math.min(Math.max(share, 0), 1) * (this.end - this.start));
    };
    canvas.addEventListener('pointerdown', (event) => {
      dragging = true;
      canvas.setPointerCapture(event.pointerId);
      scrub(event);
    });
    canvas.addEventListener('pointermove', (event) => dragging && scrub(event));
    canvas.addEventListener('pointerup', () => (dragging = false));
  }

  resize() {
    const ratio = window.devicePixelRatio || 1;
    this.width = this.canvas.clientWidth;
    this.canvas.width = Math.round(this.width * ratio);
    this.canvas.height = Math.round(this.height * ratio);
    const g = this.canvas.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    if (this.width > LABEL) this.drawRows(g);
    this.setTime(this.time);
  }

  x(t) {
    return LABEL + ((t - this.start) / Math.max(this.end - this.start, 1e-9)) * (this.width - LABEL);
  }

  drawRows(g) {
    g.font = '10px sans-serif';
    g.textBaseline = 'middle';
    let y = 2;
    this.plans.forEach((plan, j) => {
      for (let leg = 0; leg < plan.k; ++leg) {
        g.fillStyle = '#e5e7eb';
        g.fillRect(LABEL, y + 1, this.width - LABEL, ROW - 2);
        g.fillStyle = legColor(leg);
        for (const [first, last] of plan.contactRuns(leg)) {
          const x0 = this.x(plan.time[first]);
          g.fillRect(x0, y + 1, this.x(plan.time[last + 1]) - x0, ROW - 2);
        }
        g.fillStyle = '#333';
        g.fillText(this.plans.length > 1 ? `${j + 1}: ${plan.legs[leg]}` : plan.legs[leg], 4, y + ROW / 2);
        y += ROW;
      }
      y += GAP;
    });
  }

  setTime(t) {
    this.time = t;
    if (this.width > LABEL) this.cursor.style.transform = `translateX(${(this.x(t) - 1).toFixed(1)}px)`;
  }
}
