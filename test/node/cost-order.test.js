// The order a generation is handed out in: longest first by the parents'
// lengths, found by the genes a child shares with earlier individuals.
import { describe, it, expect } from 'vitest';
import { createCostOrder } from '../../lib/node/cost-order.js';

const genes = (base, n = 8) => Array.from({ length: n }, (_, g) => base + g / 100);

describe('cost order', () => {
  it('hands out first the children of long-lived parents, and in index order what it cannot guess', () => {
    const order = createCostOrder();
    const short = genes(1);
    const long = genes(2);
    const other = genes(3);
    expect(order.order([short, long])).toEqual([0, 1]); // nothing known yet
    order.learn([short, long, other], [{ steps: 10 }, { steps: 1200 }, { steps: 40 }]);
    // a crossover of short and long (half each), a near copy of other, a stranger
    const child = [...short.slice(0, 4), ...long.slice(4)];
    const mutant = [...other.slice(0, 6), 9.1, 9.2];
    const stranger = genes(7);
    const cousin = [...short.slice(0, 6), 9.3, 9.4];
    expect(order.order([stranger, cousin, mutant, child])).toEqual([3, 2, 1, 0]);
  });

  it('remembers the last two generations only', () => {
    const order = createCostOrder();
    const a = genes(1);
    order.learn([a], [{ steps: 900 }]);
    order.learn([genes(2)], [{ steps: 5 }]);
    expect(order.order([genes(5), a])).toEqual([1, 0]);
    order.learn([genes(3)], [{ steps: 5 }]);
    expect(order.order([genes(5), a])).toEqual([0, 1]); // a's generation is forgotten
  });
});
