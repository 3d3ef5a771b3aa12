// What the search-quality benchmarks share: reading a seed list and taking
// the median of a table's column.

/** "1-10" or "1,3,5-7" → the seeds. */
export const seedRange = (s) => s.split(',').flatMap((part) => {
  const m = /^(\d+)-(\d+)$/.exec(part);
  return m ? Array.from({ length: Number(m[2]) - Number(m[1]) + 1 }, (_, i) => Number(m[1]) + i) : [Number(part)];
});

/** The median, the mean of the middle two for an even count; NaN for none. */
export const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  if (!s.length) return NaN;
  const m = Math.floor(s.length / 2);
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
