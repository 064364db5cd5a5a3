//! The bundled rule files: they check clean, and the paper's controller's IR
//! and both bundled controllers' decisions on fixed grids are snapshots.

use super::common::{build, files_with_extension, relative, source};
use bbfm::engine::Engine;
use std::fmt::Write as _;

/// `rules/paper/*-as-printed.bbfm` reproduce the paper's misprints on purpose
/// (they are lint fixtures); everything else in `rules/` must be clean.
fn is_as_printed(path: &std::path::Path) -> bool {
    relative(path).starts_with("rules/paper/") && relative(path).ends_with("-as-printed.bbfm")
}

#[test]
fn every_bundled_rule_file_checks_clean() {
    let files = files_with_extension("rules", "bbfm");
    assert!(files.len() >= 2);
    for path in files.into_iter().filter(|p| !is_as_printed(p)) {
        let file = source(&relative(&path));
        let analysis = bbfm::frontend::analyse(&file);
        assert!(
            analysis.diagnostics.is_empty(),
            "{}",
            bbfm::render::render(&file, &analysis.diagnostics)
        );
    }
}

#[test]
fn ir_of_the_paper_controller() {
    let (controller, _) = build("rules/bbfm.bbfm");
    insta::assert_json_snapshot!(controller);
}

/// The grid: each sonar group at 0.3, 0.8, 1.5 and 4 m (near, medium, far, nothing),
/// alpha at -2.5, -0.7, 0, 0.7, 2.5 rad, and (rho, e_d) either close and closing in or
/// far and moving away: 4^3 * 5 * 2 = 640 input vectors.
fn grid() -> Vec<[f64; 6]> {
    let distances = [0.3, 0.8, 1.5, 4.0];
    let alphas = [-2.5, -0.7, 0.0, 0.7, 2.5];
    let goals = [(0.3, -0.02), (8.0, 0.05)];
    let mut grid = Vec::new();
    for &d_l in &distances {
        for &d_f in &distances {
            for &d_r in &distances {
                for &alpha in &alphas {
                    for &(rho, e_d) in &goals {
                        grid.push([d_l, d_f, d_r, alpha, rho, e_d]);
                    }
                }
            }
        }
    }
    grid
}

#[test]
fn decisions_of_the_paper_controller_on_a_fixed_grid() {
    let (controller, tables) = build("rules/bbfm.bbfm");
    let names: Vec<&str> = controller.inputs.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        ["d_l", "d_f", "d_r", "alpha", "rho", "e_d"],
        "the grid assumes this input order"
    );
    let mut engine = Engine::new(tables);
    let mut text = String::from("d_l   d_f   d_r   alpha  rho   e_d    ->  u      omega\n");
    let grid = grid();
    assert!(grid.len() >= 500);
    for point in &grid {
        let decision = engine.decide(point).expect("valid inputs");
        let plain = bbfm::reference::decide(&controller, point).expect("valid inputs");
        assert_eq!(
            decision,
            plain.as_slice(),
            "engine and plain evaluator differ at {point:?}"
        );
        let [d_l, d_f, d_r, alpha, rho, e_d] = point;
        let _ = writeln!(
            text,
            "{d_l:<5} {d_f:<5} {d_r:<5} {alpha:<6} {rho:<5} {e_d:<6} ->  {:<6.2} {:.2}",
            decision[0], decision[1]
        );
    }
    insta::assert_snapshot!(text);
}

/// The extended controller's grid: the front (held), both sides (the
/// diagonals and the single sonars read like their side or the front, held
/// like raw), the target in five directions, near or far, the previous turn
/// (turning hard from a stop, or going straight at 0.5 m/s), and escape's
/// memory (none; following a wall on the right after 10 s without progress,
/// as near as ever; on the left, 2 m farther than the best):
/// 4 * 3 * 3 * 5 * 2 * 3 * 3 = 3240.
#[test]
fn decisions_of_the_extended_controller_on_a_fixed_grid() {
    let (controller, tables) = build("rules/bbfm-plus.bbfm");
    let names: Vec<&str> = controller.inputs.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "d_f_hold",
            "d_3_hold",
            "d_6_hold",
            "d_1",
            "d_2",
            "d_3",
            "d_4",
            "d_5",
            "d_6",
            "d_7",
            "d_8",
            "rho_gap",
            "d_l",
            "d_r",
            "d_l_hold",
            "d_r_hold",
            "alpha",
            "rho",
            "omega_prev",
            "u_prev",
            "follow_prev",
            "stall_s"
        ],
        "the grid assumes this input order"
    );
    let mut engine = Engine::new(tables);
    let mut text = String::from(
        "d_f   d_l   d_r   alpha rho  w_prev follow stall gap ->  u      omega  follow\n",
    );
    let mut count = 0;
    for d_f in [0.08, 0.3, 0.7, 2.0] {
        for d_l in [0.08, 0.3, 2.0] {
            for d_r in [0.08, 0.3, 2.0] {
                for alpha in [-2.5, -0.5, 0.0, 0.5, 2.5] {
                    for rho in [0.2, 5.0] {
                        for omega_prev in [-1.5, 0.0, 1.5] {
                            let memories = [(0.0, 0.0, 0.0), (1.0, 10.0, 0.0), (-1.0, 10.0, 2.0)];
                            for (follow, stall, gap) in memories {
                                let u_prev = if omega_prev == 0.0 { 0.5 } else { 0.0 };
                                let point = [
                                    d_f, d_r, d_l, d_r, d_r, d_r, d_f, d_f, d_l, d_l, d_l, gap,
                                    d_l, d_r, d_l, d_r, alpha, rho, omega_prev, u_prev, follow,
                                    stall,
                                ];
                                let decision = engine.decide(&point).expect("valid inputs");
                                let plain = bbfm::reference::decide(&controller, &point)
                                    .expect("valid inputs");
                                assert_eq!(
                                    decision,
                                    plain.as_slice(),
                                    "engine and plain evaluator differ at {point:?}"
                                );
                                count += 1;
                                let _ = writeln!(
                                    text,
                                    "{d_f:<5} {d_l:<5} {d_r:<5} {alpha:<5} {rho:<4} {omega_prev:<6} {follow:<6} {stall:<5} {gap:<3} ->  {:<6.2} {:<6.2} {:.2}",
                                    decision[0], decision[1], decision[2]
                                );
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(count, 3240);
    insta::assert_snapshot!(text);
}
