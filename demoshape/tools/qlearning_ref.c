/* The Q-learning kernel of demoshape/core/qlearning.py as a tight serial C loop: the yardstick of `demoshape bench`.
 *
 * Exactly the kernel's algorithm, so that the ratio compares the same work: the inline xorshift64* generator
 * (one state per run), epsilon-greedy with the same draw (u from the high 53 bits; a tie among greedy actions
 * broken by the low 11 bits), the maze as tables next_state[s, a] (int32) and reward[s, a], one goal state,
 * optional potential-based shaping, and the same floating-point operations in the same order. It returns the
 * same returns and leaves the same Q tables and generator states, bit for bit (tests/core/test_c_reference.py).
 * Built with `cc -O2 -ffp-contract=off`: no fused multiply-add, as in numba's default (non-fastmath) code.
 */
#include <stdint.h>

#define MUL 0x2545F4914F6CDD1DULL
#define UNIT (1.0 / 9007199254740992.0) /* 2**-53 */

/* Python's max(a, b): the first of equals (b only when strictly greater). */
static inline double max2(double a, double b) { return b > a ? b : a; }

void qlearning_ref(double *q, uint64_t *rng, int64_t runs, int64_t n_states, const int32_t *nxt, const double *rew,
                   int64_t goal, const double *potential, int32_t shaped, int64_t start, double alpha, double gamma,
                   double epsilon, int64_t n_episodes, int64_t max_steps, double *returns, int64_t *steps) {
    for (int64_t run = 0; run < runs; run++) {
        double *qr = q + run * n_states * 4;
        uint64_t state = rng[run];
        for (int64_t e = 0; e < n_episodes; e++) {
            int64_t s = start;
            double total = 0.0;
            int64_t n = 0;
            while (n < max_steps) {
                state ^= state >> 12;
                state ^= state << 25;
                state ^= state >> 27;
                uint64_t draw = state * MUL;
                double u = (double)(draw >> 11) * UNIT;
                double *row = qr + s * 4;
                int64_t a;
                if (u < epsilon) {
                    a = (int64_t)(u / epsilon * 4.0);
                } else {
                    double q0 = row[0], q1 = row[1], q2 = row[2], q3 = row[3];
                    double best = max2(max2(q0, q1), max2(q2, q3));
                    int64_t e0 = q0 == best, e1 = q1 == best, e2 = q2 == best, e3 = q3 == best;
                    int64_t ties = e0 + e1 + e2 + e3;
                    if (ties == 1) {
                        a = e1 + 2 * e2 + 3 * e3;
                    } else {
                        int64_t k = (int64_t)(((draw & 0x7FFULL) * (uint64_t)ties) >> 11);
                        a = 3;
                        for (int64_t b = 0; b < 4; b++) {
                            if (row[b] == best) {
                                if (k == 0) {
                                    a = b;
                                    break;
                                }
                                k--;
                            }
                        }
                    }
                }
                int64_t s2 = nxt[s * 4 + a];
                double r = rew[s * 4 + a];
                total += r;
                n++;
                if (s2 == goal) {
                    double target = r;
                    if (shaped) target -= potential[s];
                    row[a] += alpha * (target - row[a]);
                    break;
                }
                const double *next = qr + s2 * 4;
                double m = max2(max2(next[0], next[1]), max2(next[2], next[3]));
                double target = r + gamma * m;
                if (shaped) target += gamma * potential[s2] - potential[s];
                row[a] += alpha * (target - row[a]);
                s = s2;
            }
            returns[run * n_episodes + e] = total;
            steps[run * n_episodes + e] = n;
        }
        rng[run] = state;
    }
}
