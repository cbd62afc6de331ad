/** Text of the "Quaternion algebra" chapter. */
const en = {
  'algebra.intro1':
    'A quaternion q = q_x i + q_y j + q_z k + q_w extends the complex numbers with three imaginary units. How two quaternions multiply follows from how i, j and k multiply, and that fits in one picture: the cycle i → j → k → i.',
  'algebra.intro2':
    'Pick a cell of the table to see one product of units. Then type any two quaternions p and q: their product pq is the sixteen products of the table, weighted by the components — and in general it is not qp.',

  'algebra.view.figure': 'Cycle',
  'algebra.view.product': 'pq and qp',
  'algebra.view.matrices': 'Matrices',
  'algebra.view.checks': 'Conjugate',

  'algebra.cycle.label':
    'Circle of arrows from i to j, from j to k and from k back to i, with 1 in the middle; the chosen product is highlighted.',
  'algebra.cycle.forward': 'From {a} to {b} follows the arrows, so the third unit comes with a plus sign.',
  'algebra.cycle.backward': 'From {a} to {b} goes against the arrows, so the third unit comes with a minus sign.',
  'algebra.cycle.square': 'Each of i, j and k times itself is −1.',
  'algebra.cycle.identity': 'Multiplying by 1 changes nothing.',

  'algebra.bars.caption': 'Sizes on one scale',
  'algebra.bars.label':
    'Bars for the components x, y, z, w and the magnitude of p, q, pq and qp, all on one scale; a dashed line marks ‖p‖‖q‖.',
  'algebra.bars.dashed': 'Dashed line:',

  'algebra.table.heading': 'Multiplication table',
  'algebra.table.legend': 'Row: the left factor a. Column: the right factor b.',
  'algebra.table.cell': '{a} times {b}: {product}',
  'algebra.table.use': 'Use a and b as p and q',
  'algebra.table.useHint':
    'Sets p to the unit a and q to the unit b, so that the product pq below is this cell in numbers.',

  'algebra.input.heading': 'The quaternions p and q',
  'algebra.input.hint':
    'Four numbers each, from −1000 to 1000, not normalized (the zero quaternion is allowed). Apply, or press Enter in a field.',
  'algebra.swap': 'Swap p and q',
  'algebra.normalize': 'Normalize {name}',
  'algebra.unit.yes': '‖{name}‖ = 1: a unit quaternion.',
  'algebra.unit.no': '‖{name}‖ ≠ 1: not a unit quaternion. Normalizing divides it by its magnitude.',
  'algebra.unit.zero': '{name} is the zero quaternion: it has no direction, so it cannot be normalized.',

  'algebra.product.heading': 'The product pq, term by term (eq. 11.8)',
  'algebra.product.lead':
    'Multiplying out the two sums gives sixteen products p_a q_b. Each carries the product of its two units from the table, which gives it its sign and the component of pq it feeds:',
  'algebra.product.numbers':
    'With the numbers of p and q, one row per component of pq (the highlighted term is the table’s chosen cell):',
  'algebra.product.row': 'Component {unit}',
  'algebra.product.compare': 'Both orders, side by side:',
  'algebra.product.differ':
    'pq ≠ qp: swapping the factors flips the sign of every term with two different imaginary units (ij = k but ji = −k). The real parts always agree; the rest differs by twice the cross product of the vector parts.',
  'algebra.product.same':
    'pq = qp here: the vector parts of p and q are parallel (or one of them is zero), so their cross product is zero, and with it the whole difference pq − qp, which is twice that cross product.',

  'algebra.matrices.heading': 'pq as a matrix times a column (eqs. 11.27, 11.28)',
  'algebra.matrices.lead':
    'Each component of pq is a linear combination of p_x, p_y, p_z, p_w, and also of q_x, q_y, q_z, q_w. So pq is a 4×4 matrix made of q times the column p, and also a 4×4 matrix made of p times the column q.',
  'algebra.matrices.right': 'M_q is built from the components of q and multiplies the column p:',
  'algebra.matrices.left': 'N_p is built from the components of p and multiplies the column q:',
  'algebra.matrices.same':
    'Both are the pq of eq. (11.8): the three agree up to rounding (the largest difference among them is {diff}).',

  'algebra.checks.heading': 'Conjugate and magnitude of a product',
  'algebra.checks.conjugate':
    'The conjugate of a product is the product of the conjugates in the opposite order. Each side computed on its own:',
  'algebra.checks.conjugateDiff':
    'The two sides agree up to rounding: they differ by at most {diff}, in the last bits of the floating-point arithmetic.',
  'algebra.checks.sameOrder': 'Keeping the order does not work: p*q* differs from (pq)* by up to {diff}.',
  'algebra.checks.sameOrderHolds': 'Here p*q* is (pq)* too, only because pq = qp.',
  'algebra.checks.norm': 'The magnitude of a product is the product of the magnitudes. Each side computed on its own:',
  'algebra.checks.normDiff':
    'The two sides agree up to rounding (they differ by {diff}, in the last bits of the floating-point arithmetic). So a product of unit quaternions is a unit quaternion again, which is what lets unit quaternions stand for rotations.',

  'algebra.prose1':
    'Walk around the cycle: ij, jk and ki each step with the arrows and give the third unit with a plus sign. Now pick ji: the same step backwards gives −k. That one sign is why pq and qp differ.',
  'algebra.prose2':
    'Choose the cell ij and press “Use a and b as p and q”: p = (1, 0, 0, 0) and q = (0, 1, 0, 0). Of the sixteen terms only p_x q_y = 1 is left, in the row of k, and pq = k.',
  'algebra.prose3':
    'Give p the magnitude 2 and q the magnitude 3, in any directions: ‖pq‖ comes out 6 every time. Normalize both, and their product is a unit quaternion again.',
  'algebra.code.general': 'General quaternions: the four numbers are kept as they are (nothing is normalized).',
  'algebra.code.unity':
    'Pure algebra: Unity’s * multiplies the same four numbers the same way, so nothing is mirrored here.',
  'algebra.code.product': 'pq as in eq. (11.8), and qp to compare:',
  'algebra.code.conjugate': 'The conjugate and the magnitude, written out:',
} as const;

export default en;
export type AlgebraKey = keyof typeof en;
