//! The constant linear part L of the split y' = L y + N(t, y) used by the
//! exponential integrator, and the matrix functions φ_k(hL) it needs.
//!
//! L is block diagonal: per bearing the pedestal-x block (x_p, ẋ_p) and the
//! pedestal-y/resonator block (y_p, r, ẏ_p, ṙ) of Eq. 4 without the contact
//! force; the 14.8 kHz resonator that limits every explicit method lives in
//! the second one. The rotor rows, the angles and the contact forces
//! (Eqs. 1–3) stay in N, so only the stiff linear supports are integrated
//! exactly. Each block is diagonalised once (L_b = V Λ V⁻¹), and
//! φ_k(hL_b) = V φ_k(hΛ) V⁻¹ costs a few complex exponentials per new h
//! (Hochbruck & Ostermann, Acta Numerica 2010, sec. 2.3, and Moler &
//! Van Loan, "Nineteen dubious ways", method 14: fine for the small,
//! well-conditioned, non-defective blocks checked below). A block that is
//! defective or ill-conditioned is left out of L (its terms stay in N),
//! which keeps the method correct, only slower.

use nalgebra::{Complex, DMatrix};

use super::phi_functions::phi;
use crate::model::parameters::Parameters;
use crate::model::state::{
    State, PEDESTAL_X, PEDESTAL_Y, RESONATOR_DEFLECTION, STATE_COUNT, VELOCITY,
};

/// Largest block of L.
pub const MAX_BLOCK: usize = 4;
/// Largest accepted condition number of a block's eigenvector matrix.
const MAX_CONDITION: f64 = 1e8;

type Square = [[f64; MAX_BLOCK]; MAX_BLOCK];

/// One diagonal block of L on the states `indices[..size]`; the rest of
/// `indices` is 0 and the rest of every matrix is zero.
#[derive(Debug, Clone, Copy)]
struct Block {
    size: usize,
    indices: [usize; MAX_BLOCK],
    matrix: Square,
    eigenvalues: [Complex<f64>; MAX_BLOCK],
    /// Real and imaginary parts of the spectral projectors V e_m e_mᵀ V⁻¹:
    /// f(hL_b) = Σ_m f(hλ_m) P_m, so forming an operator is a sum of
    /// real-part products instead of two complex matrix products.
    projectors: [(Square, Square); MAX_BLOCK],
    /// How often eigenvalue m counts in Σ_m f(hλ_m) P_m: L is real, so a
    /// complex eigenvalue's conjugate has the conjugate projector and the
    /// pair sums to 2 Re(f(hλ) P). The one with Im λ > 0 counts twice, its
    /// partner not at all (half the φ-functions), a real one once.
    multiplicity: [f64; MAX_BLOCK],
}

impl Block {
    /// Diagonalises `matrix`; None when it is defective or ill-conditioned.
    fn diagonalised(indices: &[usize], matrix: &DMatrix<f64>) -> Option<Block> {
        let n = indices.len();
        let zero = Complex::new(0.0, 0.0);
        let lambdas = matrix.clone().complex_eigenvalues();
        let complex = matrix.map(|x| Complex::new(x, 0.0));
        let mut v = DMatrix::<Complex<f64>>::zeros(n, n);
        for (k, &lambda) in lambdas.iter().enumerate() {
            // The eigenvector is the right singular vector of A − λI with the
            // smallest singular value.
            let shifted = &complex - DMatrix::<Complex<f64>>::identity(n, n) * lambda;
            let svd = shifted.svd(false, true);
            let v_t = svd.v_t?;
            let smallest = (0..n)
                .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))?;
            for i in 0..n {
                v[(i, k)] = v_t[(smallest, i)].conj();
            }
        }
        let w = v.clone().try_inverse()?;
        if v.norm() * w.norm() > MAX_CONDITION {
            return None;
        }
        // V Λ V⁻¹ must give the block back.
        let lambda = DMatrix::from_diagonal(&lambdas);
        let rebuilt = &v * lambda * &w;
        let error = (rebuilt - &complex).norm();
        if error.is_nan() || error > 1e-10 * matrix.norm() {
            return None;
        }
        let square = [[0.0; MAX_BLOCK]; MAX_BLOCK];
        let mut block = Block {
            size: n,
            indices: [0; MAX_BLOCK],
            matrix: square,
            eigenvalues: [zero; MAX_BLOCK],
            projectors: [(square, square); MAX_BLOCK],
            multiplicity: [0.0; MAX_BLOCK],
        };
        for k in 0..n {
            let lambda = lambdas[k];
            let has_partner = (0..n)
                .any(|j| j != k && (lambdas[j] - lambda.conj()).norm() <= 1e-12 * lambda.norm());
            block.multiplicity[k] = match (has_partner, lambda.im) {
                (true, im) if im > 0.0 => 2.0,
                (true, _) => 0.0,
                (false, _) => 1.0,
            };
        }
        // A real matrix's eigenvalues pair up: every weight-0 one must have
        // a weight-2 partner, or the sum would lose a term.
        let weight: f64 = block.multiplicity[..n].iter().sum();
        if weight != n as f64 {
            return None;
        }
        for i in 0..n {
            block.indices[i] = indices[i];
            block.eigenvalues[i] = lambdas[i];
            for j in 0..n {
                block.matrix[i][j] = matrix[(i, j)];
                for m in 0..n {
                    let p = v[(i, m)] * w[(m, j)];
                    block.projectors[m].0[i][j] = p.re;
                    block.projectors[m].1[i][j] = p.im;
                }
            }
        }
        Some(block)
    }
}

/// Which matrix function of hL a [`StepOperators`] entry holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Operator {
    /// e^{hL/2}.
    HalfExponential = 0,
    /// (h/2) φ_1(hL/2).
    HalfPhi1 = 1,
    /// e^{hL}.
    Exponential = 2,
    /// h (φ_1 − 3φ_2 + 4φ_3): ETDRK4 weight of N(u).
    Weight1 = 3,
    /// 2h (φ_2 − 2φ_3): ETDRK4 weight of N(a) and N(b).
    Weight2 = 4,
    /// h (−φ_2 + 4φ_3): ETDRK4 weight of N(c).
    Weight3 = 5,
    /// 2h (2φ_3 − φ_2): ETDRK4 minus the exponential trapezoidal rule is
    /// this times N_u − N_a − N_b + N_c (see `exponential.rs`).
    ErrorWeight = 6,
}

const OPERATOR_COUNT: usize = 7;

/// Most diagonal blocks L may have (the model has four).
pub const MAX_LINEAR_BLOCKS: usize = 4;

/// The real matrices f(hL_b) of every block for one step size h, and the
/// scalars f(0) h-weights for the states outside L.
#[derive(Debug, Clone)]
pub struct StepOperators {
    step: f64,
    scalars: [f64; OPERATOR_COUNT],
    matrices: [[Square; OPERATOR_COUNT]; MAX_LINEAR_BLOCKS],
}

impl StepOperators {
    /// Operators for no step size yet (h = NaN never matches).
    pub fn empty() -> Self {
        StepOperators {
            step: f64::NAN,
            scalars: [0.0; OPERATOR_COUNT],
            matrices: [[[[0.0; MAX_BLOCK]; MAX_BLOCK]; OPERATOR_COUNT]; MAX_LINEAR_BLOCKS],
        }
    }

    /// The step size these operators belong to.
    pub fn step(&self) -> f64 {
        self.step
    }
}

/// The block-diagonal linear part of the system; L = 0 on the states
/// outside its blocks.
#[derive(Debug, Clone)]
pub struct LinearPart {
    blocks: [Option<Block>; MAX_LINEAR_BLOCKS],
    count: usize,
    /// Blocks of size > 1 that could not be diagonalised and were left in N.
    rejected: usize,
    /// The largest |λ| of L [1/s].
    radius: f64,
}

impl LinearPart {
    /// L from blocks given as (state indices, matrix), every other state free.
    /// A block that cannot be diagonalised safely is left out (counted in
    /// [`LinearPart::rejected_blocks`]).
    pub fn from_blocks(blocks: &[(&[usize], DMatrix<f64>)]) -> LinearPart {
        let mut out = LinearPart {
            blocks: [None; MAX_LINEAR_BLOCKS],
            count: 0,
            rejected: 0,
            radius: 0.0,
        };
        let mut covered = [false; STATE_COUNT];
        for (indices, matrix) in blocks {
            assert!(indices.len() <= MAX_BLOCK && matrix.nrows() == indices.len());
            match Block::diagonalised(indices, matrix) {
                Some(block) => {
                    for &i in indices.iter() {
                        assert!(!covered[i], "state {i} is in two blocks");
                        covered[i] = true;
                    }
                    assert!(out.count < MAX_LINEAR_BLOCKS, "too many blocks");
                    out.blocks[out.count] = Some(block);
                    out.count += 1;
                }
                None => out.rejected += 1,
            }
        }
        out.radius = out.blocks[..out.count]
            .iter()
            .flatten()
            .flat_map(|b| b.eigenvalues[..b.size].iter().map(|l| l.norm()))
            .fold(0.0, f64::max);
        out
    }

    /// The supports of Eq. 4 without the contact force: per bearing the
    /// pedestal-x block and the pedestal-y/resonator block, in the state
    /// layout of `state.rs` (r = y_r − y_p, so r̈ = ÿ_r − ÿ_p).
    pub fn of_supports(params: &Parameters) -> LinearPart {
        let mut blocks = Vec::new();
        let mut index_sets = [[0usize; 2]; 2];
        let mut y_sets = [[0usize; 4]; 2];
        for i in 0..2 {
            let x = PEDESTAL_X[i];
            index_sets[i] = [x, x + VELOCITY];
            let (y, r) = (PEDESTAL_Y[i], RESONATOR_DEFLECTION[i]);
            y_sets[i] = [y, r, y + VELOCITY, r + VELOCITY];
        }
        for (i, s) in params.supports.iter().enumerate() {
            let (mp, kp, cp) = (s.pedestal_mass_kg, s.pedestal_stiffness, s.pedestal_damping);
            let (mr, kr, cr) = (
                s.resonator_mass_kg,
                s.resonator_stiffness,
                s.resonator_damping,
            );
            let x_block = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -kp / mp, -cp / mp]);
            // Rows: ẏ_p, ṙ, ÿ_p = (−k_p y_p − c_p ẏ_p + k_r r + c_r ṙ)/m_p,
            // r̈ = −(k_r r + c_r ṙ)/m_r − ÿ_p.
            let y_block = DMatrix::from_row_slice(
                4,
                4,
                &[
                    0.0,
                    0.0,
                    1.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    1.0,
                    -kp / mp,
                    kr / mp,
                    -cp / mp,
                    cr / mp,
                    kp / mp,
                    -kr / mr - kr / mp,
                    cp / mp,
                    -cr / mr - cr / mp,
                ],
            );
            blocks.push((&index_sets[i][..], x_block));
            blocks.push((&y_sets[i][..], y_block));
        }
        LinearPart::from_blocks(&blocks)
    }

    /// Blocks that were left in N because they could not be diagonalised.
    pub fn rejected_blocks(&self) -> usize {
        self.rejected
    }

    /// The largest |λ| of L [1/s].
    pub fn spectral_radius(&self) -> f64 {
        self.radius
    }

    fn linear_blocks(&self) -> impl Iterator<Item = &Block> {
        self.blocks[..self.count].iter().flatten()
    }

    /// L y.
    #[inline]
    pub fn apply(&self, y: &State) -> State {
        let mut out = State::zeros();
        for b in self.linear_blocks() {
            match b.size {
                2 => matrix_product::<2>(b, &b.matrix, y, &mut out),
                _ => matrix_product::<MAX_BLOCK>(b, &b.matrix, y, &mut out),
            }
        }
        out
    }

    /// Fills `ops` with the matrix functions of hL for step size h.
    pub fn operators(&self, h: f64, ops: &mut StepOperators) {
        // Outside L: φ_k(0) = 1/k!, which makes the scheme classical RK4.
        ops.scalars = [1.0, h / 2.0, 1.0, h / 6.0, h / 3.0, h / 6.0, -h / 3.0];
        for (slot, b) in ops.matrices.iter_mut().zip(self.linear_blocks()) {
            for matrix in slot.iter_mut() {
                *matrix = [[0.0; MAX_BLOCK]; MAX_BLOCK];
            }
            let modes = b.eigenvalues[..b.size]
                .iter()
                .zip(&b.projectors)
                .zip(b.multiplicity);
            for ((lambda, (p_re, p_im)), multiplicity) in modes {
                if multiplicity == 0.0 {
                    continue;
                }
                let half = phi(*lambda * (h / 2.0));
                let [e, p1, p2, p3] = phi(*lambda * h);
                // Scalar functions of this eigenvalue, in Operator order.
                let scalars = [
                    half[0],
                    half[1] * (h / 2.0),
                    e,
                    (p1 - p2 * 3.0 + p3 * 4.0) * h,
                    (p2 - p3 * 2.0) * (2.0 * h),
                    (p3 * 4.0 - p2) * h,
                    (p3 * 2.0 - p2) * (2.0 * h),
                ];
                for (matrix, f) in slot.iter_mut().zip(scalars) {
                    let f = f * multiplicity;
                    for i in 0..b.size {
                        for j in 0..b.size {
                            matrix[i][j] += f.re * p_re[i][j] - f.im * p_im[i][j];
                        }
                    }
                }
            }
        }
        ops.step = h;
    }

    /// Σ_k op_k(hL) v_k for up to four terms: scalars on the states outside
    /// L, the blocks' matrices on theirs.
    #[inline]
    pub fn combine(&self, ops: &StepOperators, terms: &[(Operator, &State)]) -> State {
        let mut out = State::zeros();
        for &(op, v) in terms {
            out.axpy(ops.scalars[op as usize], v, 1.0);
        }
        for (b, slot) in self.linear_blocks().zip(&ops.matrices) {
            // Fixed-size products unroll and vectorise; the pedestal-x
            // blocks are 2×2, the pedestal-y/resonator blocks 4×4.
            match b.size {
                2 => block_product::<2>(b, slot, terms, &mut out),
                _ => block_product::<MAX_BLOCK>(b, slot, terms, &mut out),
            }
        }
        out
    }
}

/// Σ_k M_k v_k on the states of block `b` (its first N rows and columns,
/// N ≥ its size; the padding is zero), written into `out`.
#[inline(always)]
fn block_product<const N: usize>(
    b: &Block,
    slot: &[Square; OPERATOR_COUNT],
    terms: &[(Operator, &State)],
    out: &mut State,
) {
    let mut block = [0.0; N];
    for &(op, v) in terms {
        accumulate::<N>(b, &slot[op as usize], v, &mut block);
    }
    scatter(b, &block, out);
}

/// M v on the states of block `b`, written into `out`.
#[inline(always)]
fn matrix_product<const N: usize>(b: &Block, m: &Square, v: &State, out: &mut State) {
    let mut block = [0.0; N];
    accumulate::<N>(b, m, v, &mut block);
    scatter(b, &block, out);
}

/// Writes the block's own states of `out` from `block` (the padding past
/// its size is left alone: a smaller block must not write state 0).
#[inline(always)]
fn scatter<const N: usize>(b: &Block, block: &[f64; N], out: &mut State) {
    for (i, value) in block.iter().enumerate().take(b.size) {
        out[b.indices[i]] = *value;
    }
}

/// block += M v over the first N rows and columns, v gathered from the
/// block's states.
#[inline(always)]
fn accumulate<const N: usize>(b: &Block, m: &Square, v: &State, block: &mut [f64; N]) {
    let x: [f64; N] = std::array::from_fn(|j| v[b.indices[j]]);
    for (value, row) in block.iter_mut().zip(m) {
        for (a, xj) in row.iter().zip(&x) {
            *value += a * xj;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    #[test]
    fn blocks_smaller_than_four_touch_only_their_states() {
        // A 1×1 block on state 5 (λ = −2) and a 3×3 one on states 1, 2, 9:
        // the padded products must not write the padding's index 0.
        let three =
            DMatrix::from_row_slice(3, 3, &[-1.0, 0.5, 0.0, 0.0, -3.0, 0.2, 0.1, 0.0, -5.0]);
        let linear = LinearPart::from_blocks(&[
            (&[5], DMatrix::from_element(1, 1, -2.0)),
            (&[1, 2, 9], three.clone()),
        ]);
        assert_eq!(linear.rejected_blocks(), 0);
        let y = State::from_fn(|i, _| 1.0 + i as f64);
        let ly = linear.apply(&y);
        assert_eq!(ly[0], 0.0);
        assert_eq!(ly[5], -2.0 * y[5]);
        let x = three * nalgebra::DVector::from_vec(vec![y[1], y[2], y[9]]);
        for (k, i) in [1, 2, 9].into_iter().enumerate() {
            assert!((ly[i] - x[k]).abs() < 1e-12, "state {i}");
        }
        let h = 0.1;
        let mut ops = StepOperators::empty();
        linear.operators(h, &mut ops);
        let e = linear.combine(&ops, &[(Operator::Exponential, &y)]);
        // Outside L, e^{h·0} = 1.
        assert_eq!(e[0], y[0]);
        assert!((e[5] - (-2.0 * h).exp() * y[5]).abs() < 1e-12);
    }
}
