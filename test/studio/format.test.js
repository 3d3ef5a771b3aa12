// The page's number formats (studio/format.js): one way each, wherever shown.
import { describe, it, expect } from 'vitest';
import { points, metres, mass, duration, count } from '../../studio/format.js';

describe('the studio page\'s number formats', () => {
  it('writes points with one decimal and separators, metres with two, counts whole', () => {
    expect([points(60222.14), points(-400000), points(0.05), points(NaN)]).toEqual(['60,222.1', '-400,000.0', '0.1', '–']);
    expect([metres(6.2), metres(-0.004)]).toEqual(['6.20 m', '0.00 m']);
    expect(count(6000)).toBe('6,000');
  });

  it('writes masses to two significant digits, grams below 0.1 kg (no human of "0.5 kg")', () => {
    expect([mass(52.4), mass(0.524), mass(0.1), mass(0.0456), mass(1234), mass(0)]).toEqual(['52 kg', '0.52 kg', '0.1 kg', '46 g', '1,200 kg', '0 kg']);
  });

  it('says a duration as a person would, never "about under a second"', () => {
    expect([duration(0.4), duration(44.6), duration(80), duration(83), duration(599), duration(7500), duration(3600)])
      .toEqual(['under a second', '45 s', '1 min 20 s', '1 min 20 s', '10 min', '2 h 5 min', '1 h']);
  });
});
