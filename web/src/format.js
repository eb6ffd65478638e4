// Number formatting for the page.

export function fmt(v, digits = 3) {
  if (v == null || !Number.isFinite(v)) return '—';
  const r = v.toFixed(digits);
  return r === '-' + (0).toFixed(digits) ? (0).toFixed(digits) : r;
}

export function fmtSigned(v, digits = 3) {
  if (v == null || !Number.isFinite(v)) return '—';
  const r = fmt(v, digits);
  return v > 0 && r !== (0).toFixed(digits) ? '+' + r : r;
}

export function fmtCI(ci, digits = 3, signed = false) {
  if (!Array.isArray(ci) || ci.length !== 2) return '—';
  const f = signed ? fmtSigned : fmt;
  return `[${f(ci[0], digits)}, ${f(ci[1], digits)}]`;
}

export function fmtDuration(sec) {
  if (sec == null || !Number.isFinite(sec)) return '—';
  if (sec < 60) return `${sec < 10 ? sec.toFixed(2) : sec.toFixed(1)} s`;
  const m = Math.floor(sec / 60), s = Math.round(sec - 60 * m);
  if (m < 60) return `${m} min ${s} s`;
  return `${Math.floor(m / 60)} h ${m % 60} min`;
}

// Up to 4 significant digits, for scores, metrics and features.
export function fmtSig(v) {
  if (v == null || !Number.isFinite(v)) return '—';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) return v.toExponential(3);
  return String(Number(v.toPrecision(4)));
}
