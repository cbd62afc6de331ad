/**
 * Text of the "Quaternion and Matrix" chapter. `$…$` marks inline math in the
 * sentences the chapter typesets (fixed TeX and our own numbers only).
 */
const en = {
  'matrix.intro1':
    'A unit quaternion and a rotation matrix are two ways of writing one rotation. Here you go both ways with live numbers: the lecture’s 4×4 matrix built from q, and q read back from a matrix, step by step.',
  'matrix.intro2':
    'The lecture’s way back divides by 4q_w, so it breaks down near 180°, where q_w is close to 0. The robust way takes the largest component first and never divides by less than 2.',
  'matrix.view.teapot': 'Teapot',
  'matrix.view.matrix': 'q → M',
  'matrix.view.steps': 'M → q',
  'matrix.view.robust': 'Robust',
  'matrix.view.sweep': 'To 180°',
  'matrix.view.derivation': 'Eq. 11.29',
  'matrix.view.teapotLabel': 'Teapot turned by the rotation matrix of q',
  'matrix.caption': '{angle} about u = ({x}, {y}, {z})',
  'matrix.caption.identity': 'No rotation: q = (0, 0, 0, 1)',

  'matrix.input.heading': 'Choose the rotation',
  'matrix.examples': 'Examples',
  'matrix.example.lecture': 'Lecture example',
  'matrix.example.lectureHint': 'Rz(−45°) Ry(60°) Rx(45°) from the Euler slide, as a quaternion.',
  'matrix.example.near': 'Near 180°',
  'matrix.example.nearHint':
    '179.98° about (1, 2, 2). Its matrix written with 6 decimals, in “Towards 180°”: the lecture’s method gives nonsense.',
  'matrix.example.half': 'Exactly 180°',
  'matrix.example.halfHint': '180° about (1, 2, 2): q_w = 0, and the lecture’s method divides by zero.',

  'matrix.typed.heading': 'Type a 3×3 matrix',
  'matrix.typed.hint':
    'Nine numbers, row by row. A rotation has orthonormal rows and determinant +1. Numbers copied with the 4 decimals the page prints are close enough: they are corrected to the nearest rotation. Exact forms such as √2/2 and 1/3 may be typed too.',
  'matrix.typed.entry': 'Row {row}, column {col}',
  'matrix.typed.apply': 'Apply matrix',
  'matrix.typed.reset': 'Show the current matrix',
  'matrix.typed.notNumber': 'Row {row}, column {col} is not a number.',
  'matrix.typed.notOrthonormal':
    'Not a rotation: the rows are not orthonormal. The largest entry of M Mᵀ − I is {error} (a rotation has 0; up to {tolerance} is accepted), and det M = {det}.',
  'matrix.typed.determinant':
    'Not a rotation: det M = {det}, further than {tolerance} from +1. The rows are nearly orthonormal but all a little too long or too short.',
  'matrix.typed.reflection':
    'Not a rotation: det M = {det}. This matrix is a reflection (a mirror image); a rotation has det M = +1.',
  'matrix.typed.kept': 'Kept the last rotation.',
  'matrix.typed.fromLink': 'The matrix m in the link was not used; q is shown instead.',
  'matrix.typed.applied':
    'Applied: a rotation up to rounding (largest entry of M Mᵀ − I: {error}, det M = {det}). It was replaced by its nearest rotation, which moves no entry by more than {change}; the sections below convert that rotation.',
  'matrix.typed.active': 'The matrix you typed is in use; changing q replaces it.',

  'matrix.q2m.heading': 'Quaternion → matrix',
  'matrix.q2m.lead':
    'The lecture’s matrix of a unit quaternion $\\mathbf q = (q_x, q_y, q_z, q_w)$, every entry written in its components:',
  'matrix.q2m.numbers': 'With the numbers of this q:',
  'matrix.q2m.sign':
    'This q has $q_w < 0$. Its negative $-\\mathbf q$ gives the very same matrix, so the way back returns $-\\mathbf q$, the one with $q_w \\ge 0$.',
  'matrix.entry.legend': 'Entry to work out',
  'matrix.entry.hint':
    'The columns of M are where the x, y and z axes end up: compare them with the teapot’s own X, Y and Z.',

  'matrix.steps.heading': 'Matrix → quaternion: the lecture’s method',
  'matrix.steps.fromQ': 'It starts from the matrix M of q above.',
  'matrix.steps.fromTyped': 'It starts from the matrix you typed:',
  'matrix.steps.correct':
    'First make it a rotation. Typed numbers are rounded, so the rows are not exactly orthonormal (the largest entry of $\\mathbf M\\mathbf M^{\\mathsf T} - I$ is {error}), and the steps below would divide that error by $4q_w$. The nearest rotation $\\mathbf R$ is the polar decomposition $\\mathbf M = \\mathbf R\\mathbf S$ ($\\mathbf S$ symmetric): unlike Gram–Schmidt it is the closest rotation of all, and it treats the three rows alike.',
  'matrix.steps.correctExact':
    'It is a rotation already: its rows are orthonormal to the last digit, so its nearest rotation $\\mathbf R$ is the matrix itself. The steps below convert it, with $m_{44} = 1$:',
  'matrix.steps.correctSize':
    'The correction is $\\lVert\\mathbf R - \\mathbf M\\rVert = {size}$ (the square root of the sum of the squared changes), and no entry moves by more than {change}. The steps below convert $\\mathbf R$, with $m_{44} = 1$:',
  'matrix.steps.indices': 'Indices count from 1, as in the lecture: $m_{21}$ is row 2, column 1.',
  'matrix.steps.sum':
    'Add up the four diagonal entries. The squares of $q_x, q_y, q_z$ cancel, since $q_x^2 + q_y^2 + q_z^2 = 1 - q_w^2$:',
  'matrix.steps.trace':
    'A 3×3 matrix has no $m_{44}$: its trace, $m_{11} + m_{22} + m_{33} = 4q_w^2 - 1$, is {trace} here.',
  'matrix.steps.root': 'So $q_w$ is half the square root (the lecture takes the positive root):',
  'matrix.steps.z': 'Subtract $m_{12}$ from $m_{21}$: the $q_xq_y$ terms cancel, and dividing by $4q_w$ gives $q_z$:',
  'matrix.steps.xy': 'In the same way, $m_{32} - m_{23} = 4q_wq_x$ and $m_{13} - m_{31} = 4q_wq_y$:',
  'matrix.steps.result': 'The quaternion it gives:',
  'matrix.steps.ok.same':
    'Right. Here $q_w$ is the largest component, so this is exactly what the robust method does too.',
  'matrix.steps.ok.small':
    'Right to the digits shown. But it divides by $4q_w = {divisor}$ where the robust method divides by {robust}: every error in the entries grows {amp} times here.',
  'matrix.steps.wrong':
    'Wrong: this q is off by up to {error}, and its length is {norm} instead of 1. Near 180° $q_w$ is tiny, so the small rounding errors in the entries were divided by $4q_w = {divisor}$ and blew up ({amp} times).',
  'matrix.steps.fails.zero':
    'It fails: the diagonal adds up to exactly 0, so $q_w = 0$ and every other component is a division by zero (NaN or ∞). A 180° rotation has $q_w = 0$: this method cannot reach it.',
  'matrix.steps.fails.negative':
    'It fails: rounding made the diagonal add up to {sum}, below 0, and a negative number has no real square root (NaN).',
  'matrix.steps.fails.other': 'It fails: $4q_w = {divisor}$ is so small that the divisions overflow (NaN or ∞).',
  'matrix.steps.truth': 'The right value, from the robust method: $4q_w^2 = {truth}$.',

  'matrix.robust.heading': 'The robust method',
  'matrix.robust.squares':
    'The diagonal alone gives all four squares: each $4q_c^2$ is 1 plus or minus the three diagonal entries.',
  'matrix.robust.choice':
    'The largest is $4{c}^2 = {square}$, so ${c}$ comes first, as half the square root of that square (the diagonal entries that decide it are marked). The four squares add up to 4, so the largest is at least 1: ${c} \\ge \\tfrac12$, and no division is by less than 2.',
  'matrix.robust.rest':
    'The other three come from sums and differences of the off-diagonal entries, divided by $4{c} = {divisor}$:',
  'matrix.robust.flip':
    '$q_w$ came out negative, so all four components are negated: $-\\mathbf q$ is the same rotation, and now $q_w \\ge 0$ as in the lecture’s method.',
  'matrix.robust.result': 'The quaternion, with $q_w \\ge 0$:',
  'matrix.robust.branch': 'Found first, from the root of its square: ${c}$',

  'matrix.sweep.heading': 'Towards 180°: both methods on a rounded matrix',
  'matrix.sweep.lead':
    'Turn by θ about an axis, write the matrix down with a few decimals as a page prints it, and read q back both ways. Each result is compared with the exact q of the turn.',
  'matrix.sweep.angle': 'θ, the angle of the turn',
  'matrix.sweep.about': 'Axis',
  'matrix.sweep.digits': 'Matrix written with',
  'matrix.sweep.digits4': '4 decimals',
  'matrix.sweep.digits6': '6 decimals',
  'matrix.sweep.method': 'Method',
  'matrix.sweep.error': 'Error',
  'matrix.sweep.lecture': 'Lecture’s',
  'matrix.sweep.robust': 'Robust',
  'matrix.sweep.exact': 'Exact',
  'matrix.sweep.caption':
    'q from the matrix of {angle} about {axis}, written with {digits} decimals. Error: the largest difference from the exact q in one component.',
  'matrix.sweep.ok': '{method}: right in the 4 decimals shown (error {error}).',
  'matrix.sweep.wrong': '{method}: wrong in the 4 decimals shown (error {error}).',
  'matrix.sweep.fails': '{method}: no number at all (NaN).',
  'matrix.sweep.divisor':
    'Here the lecture’s method divides by $4q_w = {divisor}$; the robust method never by less than 2.',
  'matrix.sweep.plotLabel': 'Plot: the error of each method against θ, from 90° to 180°, on logarithmic scales',
  'matrix.sweep.plotAngle': 'θ: each step ten times closer to 180°',
  'matrix.sweep.plotError': 'Error',
  'matrix.sweep.plotNaN': 'no number',
  'matrix.sweep.plotVisible': 'shows in 4 decimals',
  'matrix.sweep.note':
    'The lecture’s method divides the rounding in the entries by 4q_w, which shrinks to 0 at 180°: its error grows faster and faster, and near the half turn the square root is taken of rounding noise. The robust method divides by at least 2, so its error stays the size of the rounding. Written with more decimals, the break only moves closer to 180°.',

  'matrix.deriv.heading': 'Why this matrix: eq. (11.29)',
  'matrix.deriv.lead':
    'Each component of a product $\\mathbf p\\mathbf q$ is a linear combination of $p_x, p_y, p_z, p_w$, and also of $q_x, q_y, q_z, q_w$. So a product is a 4×4 matrix times a column: $\\mathbf p\\mathbf q = M_{\\mathbf q}\\mathbf p$ (11.27) $= N_{\\mathbf p}\\mathbf q$ (11.28). The rotation $\\mathbf q\\mathbf p\\mathbf q^*$ is two such products:',
  'matrix.deriv.which':
    '$M_{\\mathbf q^*}$ is (11.27) built on $\\mathbf q^* = (-q_x, -q_y, -q_z, q_w)$, and $N_{\\mathbf q}$ is (11.28) built on $\\mathbf q$. With this q:',
  'matrix.deriv.product': 'Their product:',
  'matrix.deriv.equal':
    'It is the matrix M of eq. (11.26) above: the largest difference between their entries is {diff}.',
  'matrix.deriv.first': 'Its first element, rewritten with $q_x^2 + q_y^2 + q_z^2 + q_w^2 = 1$:',

  'matrix.prose1':
    'Turn the teapot with the Euler sliders and watch M: its first column is where the x axis goes, the second where y goes, the third where z goes. Pick an entry to see its formula filled in with the components of q.',
  'matrix.prose2':
    'Press “Near 180°” and look at “Towards 180°”. Written with 6 decimals, the matrix of that turn is a good rotation, but its 4q_w² is about 0.0000001, smaller than the rounding in its entries. The lecture’s method takes the square root of that rounding noise and divides by it. The robust method takes the root of the largest of the four squares instead, which is never below 1. Drag θ to see where the lecture’s method starts to go wrong, and how fast.',
  'matrix.prose3':
    'q and −q are the same rotation and give the same matrix, so no way back can tell them apart: both methods return the one with q_w ≥ 0.',
  'matrix.code.toMatrix': 'The lecture’s matrix of q:',
  'matrix.code.typed': 'The typed matrix, as the rotation nearest to it, row by row:',
  'matrix.code.typedColumns': 'The typed matrix, as the rotation nearest to it; Matrix4x4’s constructor takes columns:',
  'matrix.code.back': 'And back to a quaternion; an engine may give −q, the same rotation, where the page shows w ≥ 0:',
} as const;

export default en;
export type MatrixKey = keyof typeof en;
