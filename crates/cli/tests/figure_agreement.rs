//! The `agrees` column of `cohesion figure`'s index for the trajectory figures: the
//! classifier's bare class against the paper's caption word (crates/cli/src/figure/
//! table.rs: Fig. 8a "collision", 8b "divergence", …, 15a "divergence", Mabrouk &
//! Floryan §III.B and §III.D), never the class as decorated for display ("divergence
//! (a planar configuration)"), which could match no caption.

use cohesion_cli::figure::trajectory::{Verdict, agrees, class_agrees, trajectory_case};
use cohesion_cli::figure::{Resolution, make};

fn verdict(class: &str, planar: bool) -> Verdict {
    Verdict {
        class: class.into(),
        planar,
    }
}

#[test]
fn a_matching_class_agrees_and_another_does_not() {
    // Fig. 15a, "divergence" in the paper: agrees whether or not the non-planar
    // classifier found the start planar (the decorated description is not compared).
    for planar in [false, true] {
        assert!(agrees("15a", &verdict("divergence", planar)), "{planar}");
        assert!(!agrees("15a", &verdict("collision", planar)), "{planar}");
        assert!(!agrees("15a", &verdict("braid", planar)), "{planar}");
    }
    assert_eq!(
        verdict("divergence", true).describe(),
        "divergence (a planar configuration)"
    );
    // The planar figures compare the class with the caption word itself.
    for (id, word, other) in [
        ("8a", "collision", "divergence"),
        ("8b", "divergence", "braid"),
        ("8c", "braid", "complex-braid"),
        ("8d", "complex-braid", "braid"),
        ("10a", "orbit", "complex-orbit"),
        ("10b", "complex-orbit", "orbit"),
    ] {
        assert!(class_agrees(id, word), "{id} {word}");
        assert!(!class_agrees(id, other), "{id} {other}");
    }
    // The non-planar three-scale braids are bounded non-planar motions.
    assert!(class_agrees("15b", "quasi-periodic") && class_agrees("15b", "relative-periodic"));
    assert!(!class_agrees("15b", "divergence") && !class_agrees("15c", "collision"));
    // Not a trajectory figure, or unknown: agrees with nothing.
    assert!(!class_agrees("99", ""));
}

/// The index entry of trajectory figure `id`, and the classifier's verdict on it.
fn entry(id: &str) -> (Verdict, cohesion_cli::figure::FigureNote) {
    let (_, v) = trajectory_case(id).unwrap();
    let dir = std::env::temp_dir().join(format!("cohesion-fig{id}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let note = make(id, &dir, Resolution::Quick).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!("{id}: {v:?}; {}", note.model);
    assert!(note.model.starts_with(&v.describe()), "{}", note.model);
    (v, note)
}

#[test]
fn index_entries_agree_exactly_when_the_class_is_the_captions() {
    // Fig. 8b, "divergence" in the paper: the classifier says divergence (its
    // separation grows past the divergence radius), and the entry agrees.
    let (v, note) = entry("8b");
    assert_eq!((v.class.as_str(), v.planar), ("divergence", false));
    assert_eq!(note.agrees, Some(true));
    // Fig. 15a, "divergence" in the paper: the start (2, 0, 0, −30°, −15°) is a
    // planar configuration (Δy = Δz = 0: swimmer 2's centre on swimmer 1's axis), and
    // the planar classifier finds a braid, not a divergence: the entry disagrees,
    // because the class differs, not because of the decoration.
    let (v, note) = entry("15a");
    assert!(v.planar, "{v:?}");
    assert_eq!(note.agrees, Some(v.class == "divergence"), "{v:?}");
    assert_eq!(v.class, "braid");
    assert_eq!(note.agrees, Some(false));
}
