//! The lesson engine end to end: the shipped lessons, the documented
//! examples (a theory lesson and a model with goals) and tables, broken
//! fixtures and their `file:line:column` messages.

mod common;

use common::envelope_search;
use std::path::Path;

use common::envelope_search::EnvelopeGoal;
use zeta::expr::Expr;
use zeta::format;
use zeta::lesson::Setting;
use zeta::lesson::pretty::{self, Style};
use zeta::lesson::scope::{
    BICYCLE_SIMULATION, EQUIVALENT, FUNCTIONS, Lookup, NameInfo, PENDULUM_SIMULATION, VARIABLES,
};
use zeta::lesson::{
    Exercise, GoalError, Grade, Lesson, PhysicsScope, PlotKind, Problem, Source, loader,
};
use zeta::physics::Params;
use zeta::physics::examples::design;
use zeta::physics::examples::{
    Bicycle, DEFAULT_TOLERANCES, Dynamics, Example, Simulation, SpringPendulum,
};

const DOC: &str = include_str!("../docs/lesson-format.md");
const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/lessons");

fn listed(problems: &[Problem]) -> String {
    let lines: Vec<String> = problems.iter().map(ToString::to_string).collect();
    lines.join("\n")
}

fn load_fixtures(folder: &str) -> Result<Vec<Lesson>, Vec<Problem>> {
    zeta::lesson_folder::load_dir(&Path::new(FIXTURES).join(folder))
}

#[test]
fn shipped_lessons_load_and_validate_without_problems() {
    match loader::load_embedded() {
        Ok(lessons) => assert!(!lessons.is_empty(), "no lessons embedded"),
        Err(problems) => panic!("{} problems:\n{}", problems.len(), listed(&problems)),
    }
}

/// The ```toml blocks of the format documentation, in order.
fn documented_examples() -> Vec<Source> {
    DOC.split("```toml\n")
        .skip(1)
        .map(|block| {
            let text = &block[..block.find("```").expect("the block is closed")];
            Source::new("docs/lesson-format.md".to_string(), text.to_string())
        })
        .collect()
}

/// The lesson of the `index`th ```toml block of the documentation.
fn documented_lesson(index: usize) -> Lesson {
    let sources = documented_examples();
    assert_eq!(sources.len(), 2, "a theory lesson and an example lesson");
    let mut lessons = loader::load(&sources[index..=index])
        .unwrap_or_else(|problems| panic!("{}", listed(&problems)));
    lessons.remove(0)
}

/// Whether `a` and `b` agree to `relative`.
fn close(a: f64, b: f64, relative: f64) -> bool {
    (a - b).abs() <= relative * b.abs()
}

#[test]
fn documented_example_loads_and_renders_as_documented() {
    let lesson = documented_lesson(0);
    assert_eq!(
        (lesson.id.as_str(), lesson.steps.len()),
        ("damped-frequency", 2)
    );
    let step = &lesson.steps[0];
    let rendered = step.render(&lesson.start);
    for formula in &rendered {
        let value = formula.value.as_ref().unwrap();
        let substituted = formula.substituted.as_ref().unwrap();
        for shown in [&formula.symbolic, substituted, value] {
            assert!(
                DOC.contains(shown.as_str()),
                "the doc does not show {shown}"
            );
        }
    }
    assert_eq!(rendered[0].value, Ok("19.843 rad/s".to_string()));
    assert_eq!(rendered[1].value, Ok("−2.500 ± j19.843 1/s".to_string()));
    assert!(
        step.run_checks(&lesson.start)
            .iter()
            .all(|check| check.passed)
    );
    assert_eq!(lesson.plots(), PlotKind::ALL);

    let critical = step.presets[1]
        .apply(&lesson.inputs, &lesson.start)
        .unwrap();
    let undefined = "ωd is undefined: the motion does not oscillate (ζ ≥ 1)";
    assert_eq!(step.render(&critical)[0].value, Err(undefined.to_string()));
    assert!(DOC.contains(undefined));
}

#[test]
fn documented_exercise_fields_grade_as_documented() {
    let lesson = documented_lesson(0);
    let (first, second) = (&lesson.steps[0], &lesson.steps[1]);
    let scope = first.scope(&lesson.start);
    let period = first.exercise.as_ref().unwrap();
    assert_eq!(period.id.as_deref(), Some("damped-period"));
    assert_eq!(period.grade("2*pi/omega_d", &scope), Grade::Right);
    assert_eq!(period.grade("0.3166 s", &scope), Grade::Right);
    assert_eq!(
        period.grade("2*pi/omega_n", &scope),
        Grade::Invalid(
            "ωn is not given by the question: use only m, c, k, x0, v0 and ωd".to_string()
        )
    );
    let Grade::Wrong(why) = period.grade("omega_d/(2*pi)", &scope) else {
        panic!("graded right");
    };
    assert!(
        why.ends_with("that is the frequency in Hz: the period is its reciprocal"),
        "{why}"
    );

    let radius = second.exercise.as_ref().unwrap();
    let scope = second.scope(&lesson.start);
    assert!(radius.formula);
    assert_eq!(radius.grade("sqrt(k)/sqrt(m)", &scope), Grade::Right);
    assert!(
        matches!(radius.grade("20", &scope), Grade::Wrong(why) if why.starts_with("right for these values only"))
    );
    assert!(
        matches!(radius.grade("k/m", &scope), Grade::Wrong(why) if why.ends_with("that is the radius squared"))
    );

    assert_eq!(second.broken_assumption(&lesson.start), None);
    let critical = first.presets[1]
        .apply(&lesson.inputs, &lesson.start)
        .unwrap();
    assert_eq!(
        second.broken_assumption(&critical),
        Some(("0 ≤ ζ < 1".to_string(), "ζ = 1.000".to_string()))
    );
}

#[test]
fn a_theory_lesson_edits_m_c_k_x0_v0_with_their_units() {
    let lesson = documented_lesson(0);
    let shown: Vec<(&str, &str, &str)> = lesson
        .inputs
        .parameters()
        .iter()
        .map(|p| (p.name.as_str(), p.unit.as_str(), p.start.as_str()))
        .collect();
    assert_eq!(
        shown,
        [
            ("m", "kg", "0.1"),
            ("c", "N·s/m", "0.5"),
            ("k", "N/m", "40"),
            ("x0", "m", "0.1"),
            ("v0", "m/s", "10")
        ]
    );
    assert_eq!(*lesson.start.params(), Params::REFERENCE);
    assert_eq!(lesson.start.lookup("m_eq"), None);
    assert!(lesson.inputs.goals().is_empty() && lesson.inputs.kind().is_none());
}

#[test]
fn the_pendulum_maps_to_its_equivalent_system_and_solves_its_goal() {
    let lesson = documented_lesson(1);
    let start = &lesson.start;
    let names = lesson.inputs.names();
    assert_eq!(names, ["m", "l", "k", "g", "c", "theta0", "theta_dot0"]);
    assert_eq!(lesson.inputs.kind(), Some(Example::SpringPendulum));
    let equivalent = start.params();
    assert_eq!((equivalent.m, equivalent.c), (0.5, 10.0 * 0.0625));
    assert!(close(equivalent.k, 20.0 * 0.0625 + 2.0 * 9.81 * 0.5, 1e-15));
    assert_eq!((equivalent.x0, equivalent.v0), (0.175, 0.0));
    // ωn = √(k_eq/m_eq); the tutorial's 4.703190407, and mpmath's digits.
    let omega_n = start.physics().derived().omega_n;
    assert!(close(omega_n, 4.703190407, 1e-9), "{omega_n}");
    assert!(close(omega_n, 4.703_190_406_521_939, 1e-14), "{omega_n}");
    let c_cr_damper = lesson.steps[0]
        .scope(start)
        .evaluate_str("c_cr_damper")
        .unwrap();
    assert!(close(c_cr_damper, 75.25104651, 1e-9), "{c_cr_damper}");

    // The goal: the tutorial's 21.0820942 (it prints 21.08209418 from
    // 10-digit arithmetic), and the root mpmath finds at 40 digits.
    let goal = &start.goals()[0];
    assert_eq!(
        (
            goal.name.as_str(),
            goal.unit.as_str(),
            goal.description.as_str()
        ),
        (
            "c_design",
            "N·s/m",
            "c for an envelope of 0.0035 rad at t = 3 s"
        )
    );
    let c_design = goal.value.clone().unwrap();
    assert!(close(c_design, 21.0820942, 1e-9), "{c_design}");
    assert!(close(c_design, 21.082_094_196_067_315, 1e-11), "{c_design}");
    assert_eq!(start.lookup("c_design"), Some(Lookup::Value(c_design)));
    // The numbers the documentation quotes are the ones shown.
    for formula in lesson.steps[0].render(start) {
        let value = formula.value.unwrap();
        assert!(DOC.contains(&value), "the doc does not show {value}");
    }
    assert!(DOC.contains(&format::quantity(c_design, &goal.unit)));
    assert_eq!(
        lesson.plots(),
        [PlotKind::ALL.as_slice(), &PlotKind::MODEL].concat()
    );
}

#[test]
fn example_lesson_names_resolve_model_first_then_equivalent_physics_goals() {
    let lesson = documented_lesson(1);
    let scope = lesson.steps[1].scope(&lesson.start);
    let value = |name: &str| scope.evaluate_str(name).unwrap();
    // The model's own m, c, k shadow the equivalent system's.
    assert_eq!((value("m"), value("c"), value("k")), (2.0, 10.0, 20.0));
    assert_eq!((value("m_eq"), value("c_eq")), (0.5, 0.625));
    // x0 is no model parameter here: it is the equivalent system's.
    assert_eq!((value("x0"), value("x0_eq")), (0.175, 0.175));
    // c_cr and ζ are the equivalent system's.
    let omega_n = value("omega_n");
    assert!(close(value("c_cr"), 2.0 * 0.5 * omega_n, 1e-15));
    assert!(close(value("zeta"), 0.625 / value("c_cr"), 1e-15));
    assert!(close(value("env(0)"), value("A"), 1e-15));
    assert_eq!(
        value("c_design"),
        lesson.start.goals()[0].value.clone().unwrap()
    );
}

#[test]
fn the_pendulums_target_and_time_plot_follow_the_preset_of_the_design() {
    let lesson = documented_lesson(1);
    let step = &lesson.steps[1];
    let before = &step.targets(&lesson.start)[0];
    assert!(!before.met());
    assert!(DOC.contains(&before.summary()), "{}", before.summary());
    let design = step.presets[0]
        .apply(&lesson.inputs, &lesson.start)
        .unwrap();
    assert_eq!(
        design.value("c"),
        lesson.start.goals()[0].value.clone().ok()
    );
    let after = &step.targets(&design)[0];
    assert!(after.met(), "{}", after.summary());
    assert!(DOC.contains(&after.summary()), "{}", after.summary());
    let plot = step.time_plot(&design);
    assert_eq!(
        (plot.band, plot.at, plot.span),
        (Some(0.0035), Some(3.0), Some(4.0))
    );
    assert_eq!(
        design.texts()[4],
        zeta::format::number_text(design.value("c").unwrap())
    );
}

#[test]
fn a_goal_without_a_sign_change_says_so_and_its_name_is_undefined() {
    let lesson = documented_lesson(1);
    let mut texts = lesson.inputs.start_texts();
    texts[5] = "0.001".to_string(); // θ0: the envelope is below 0.0035 for every c
    let setting = lesson.inputs.resolve(&texts).unwrap();
    let Err(GoalError::NoSignChange(message)) = &setting.goals()[0].value else {
        panic!("{:?}", setting.goals()[0].value);
    };
    assert!(
        message.starts_with("no c between 1 and 70 N·s/m makes env(3) = 0.0035: lhs − rhs is −"),
        "{message}"
    );
    assert!(message.ends_with("at c = 70, the same sign"), "{message}");
    let shown = &lesson.steps[1].render(&setting);
    assert!(shown.iter().all(|f| f.value.is_ok()));
    let scope = lesson.steps[1].scope(&setting);
    assert_eq!(
        scope.evaluate_str("c_design").unwrap_err().message(),
        format!("c_design is undefined: {message}")
    );
}

#[test]
fn an_example_lessons_errors_name_the_parameter_or_the_equivalent_quantity() {
    let lesson = documented_lesson(1);
    let with = |index: usize, text: &str| {
        let mut texts = lesson.inputs.start_texts();
        texts[index] = text.to_string();
        lesson.inputs.resolve(&texts).unwrap_err()
    };
    let unknown = with(1, "2*ll");
    assert_eq!(unknown.name(), "l");
    assert_eq!(unknown.to_string(), "l: unknown name 'll' at column 3");
    let no_mass = with(0, "0");
    assert_eq!(no_mass.name(), "m_eq");
    assert_eq!(
        no_mass.to_string(),
        "m_eq = m*l^2 must be greater than 0, got 0"
    );
    assert_eq!(with(2, "-1000").name(), "k_eq");
    let wrong = lesson.inputs.resolve(&[]).unwrap_err();
    assert_eq!(wrong.to_string(), "expected 7 parameter texts, got 0");
}

#[test]
fn the_bicycle_suspension_needs_c1_of_100_sqrt_30_not_to_oscillate() {
    let lessons = load_fixtures("good").unwrap();
    let bicycle = &lessons[2];
    assert_eq!(bicycle.inputs.kind(), Some(Example::BicycleSuspension));
    let c1_min = bicycle.start.goals()[0].value.clone().unwrap();
    assert!(close(c1_min, 547.7225575, 1e-9), "{c1_min}");
    assert!(close(c1_min, 100.0 * 30f64.sqrt(), 1e-12), "{c1_min}");
    assert!(DOC.contains(&format::quantity(c1_min, "N·s/m")));
    let step = &bicycle.steps[0];
    assert!(!step.targets(&bicycle.start)[0].met());
    let just_enough = step.presets[0]
        .apply(&bicycle.inputs, &bicycle.start)
        .unwrap();
    assert!(step.targets(&just_enough)[0].met());
    assert_eq!(just_enough.physics().regime().name(), "critically damped");
}

/// The built-in lesson `id`.
fn built_in(id: &str) -> Lesson {
    common::lessons()
        .into_iter()
        .find(|lesson| lesson.id == id)
        .unwrap_or_else(|| panic!("no lesson {id}"))
}

/// The step of `lesson` titled `title`.
fn step<'a>(lesson: &'a Lesson, title: &str) -> &'a zeta::lesson::Step {
    lesson
        .steps
        .iter()
        .find(|step| step.title == title)
        .unwrap_or_else(|| panic!("no step '{title}'"))
}

/// The pendulum of a setting's values, as the physics core builds it.
fn pendulum_of(setting: &Setting) -> SpringPendulum {
    SpringPendulum::from_values(|name| setting.value(name)).expect("every parameter")
}

#[test]
fn the_pendulum_lessons_probes_are_the_simulation_and_the_models_acceleration() {
    let lesson = built_in("spring-pendulum");
    let probes = step(&lesson, "Probes: angle, speed, acceleration");
    let settings = [lesson.start.clone()]
        .into_iter()
        .chain(probes.presets.iter().map(|preset| {
            preset
                .apply(&lesson.inputs, &lesson.start)
                .unwrap_or_else(|e| panic!("{}: {e}", preset.name))
        }))
        .collect::<Vec<_>>();
    assert_eq!(settings.len(), 4);
    for setting in &settings {
        let pendulum = pendulum_of(setting);
        let simulation = Simulation::new(pendulum);
        let scope = probes.scope(setting);
        for t in [0.5, 1.0, 2.0, 4.0] {
            let [theta, omega] = simulation.state_at(t).unwrap();
            let value = |f: &str| scope.evaluate_str(&format!("{f}({t})")).unwrap();
            assert_eq!(value("theta_nl"), theta, "θ at {t} s, c = {}", pendulum.c);
            assert_eq!(value("omega_nl"), omega, "θ̇ at {t} s");
            assert_eq!(value("alpha_nl"), pendulum.acceleration(&[theta, omega]));
            let envelope = design::nonlinear_envelope(&pendulum, t, DEFAULT_TOLERANCES).unwrap();
            assert_eq!(value("env_nl"), envelope, "envelope at {t} s");
        }
        // Every formula of the step has a value, and the differences are
        // the probes minus the linear x(t), v(t), a(t).
        assert!(probes.render(setting).iter().all(|f| f.value.is_ok()));
        let difference = scope.evaluate_str("theta_nl(1) - x(1)").unwrap();
        let linear = setting.physics().response().state(1.0).x;
        assert_eq!(difference, simulation.state_at(1.0).unwrap()[0] - linear);
    }
}

#[test]
fn the_nonlinear_goal_is_the_physics_cores_nonlinear_design() {
    let lesson = built_in("spring-pendulum");
    let goal = |name: &str| {
        let solved = lesson.start.goals().iter().find(|g| g.name == name);
        solved
            .unwrap_or_else(|| panic!("no goal {name}"))
            .value
            .clone()
            .unwrap()
    };
    let c_nonlinear = goal("c_nonlinear");
    let core = envelope_search::nonlinear_envelope_damping(
        &pendulum_of(&lesson.start),
        EnvelopeGoal::TUTORIAL,
    )
    .unwrap();
    assert!(close(c_nonlinear, core, 1e-8), "{c_nonlinear} vs {core}");
    assert!(close(core, 21.0994822, 1e-8), "{core}");

    let search = step(&lesson, "The same search on the nonlinear model");
    let scope = search.scope(&lesson.start);
    let difference = scope.evaluate_str("c_nonlinear - c_design").unwrap();
    assert_eq!(difference, c_nonlinear - goal("c_design"));
    assert!(difference > 0.0, "the nonlinear model needs more damping");
    // The target on env_nl(3) is missed at the linear design and met at the nonlinear one.
    let [linear, nonlinear] = [0, 1].map(|i| {
        search.presets[i]
            .apply(&lesson.inputs, &lesson.start)
            .unwrap()
    });
    assert_eq!(linear.value("c"), Some(goal("c_design")));
    assert!(!search.targets(&linear)[0].met());
    assert_eq!(nonlinear.value("c"), Some(c_nonlinear));
    let met = &search.targets(&nonlinear)[0];
    assert!(met.met(), "{}", met.summary());
}

#[test]
fn the_bicycle_lessons_simulation_functions_are_the_wheels_runge_kutta() {
    let lesson = built_in("bicycle-suspension");
    let setting = &lesson.start;
    let bicycle = Bicycle::from_values(|name| setting.value(name)).unwrap();
    let simulation = Simulation::new(bicycle);
    let scope = lesson.steps[0].scope(setting);
    for t in [0.005, 0.02, 0.2] {
        let [y, v] = simulation.state_at(t).unwrap();
        let value = |f: &str| scope.evaluate_str(&format!("{f}({t})")).unwrap();
        assert_eq!((value("y_sim"), value("v_sim")), (y, v), "t = {t}");
        assert_eq!(value("a_sim"), bicycle.acceleration_at(y, v));
        // The wheel is linear: the simulation is the exact response.
        let exact = setting.physics().response().state(t);
        assert!(
            (y - exact.x).abs() <= 1e-9 * exact.x.abs().max(1e-3),
            "t = {t}"
        );
    }
    let error = scope.evaluate_str("theta_nl(1)").unwrap_err();
    assert_eq!(
        error.message(),
        "theta_nl(t) exists only in a spring-pendulum lesson (model.kind = \"spring-pendulum\")"
    );
}

/// The markdown table the documentation must show for `names`.
fn table(names: &[NameInfo]) -> String {
    let mut text =
        "| name | meaning | unit | defined when |\n| --- | --- | --- | --- |\n".to_string();
    for n in names {
        text.push_str(&format!(
            "| `{}` | {} | {} | {} |\n",
            n.name, n.meaning, n.unit, n.defined
        ));
    }
    text
}

#[test]
fn documented_names_are_the_names_of_the_scope() {
    for names in [
        VARIABLES,
        FUNCTIONS,
        EQUIVALENT,
        PENDULUM_SIMULATION,
        BICYCLE_SIMULATION,
    ] {
        let expected = table(names);
        assert!(
            DOC.contains(&expected),
            "docs/lesson-format.md should show:\n{expected}"
        );
        for n in names {
            let cells = [n.name, n.meaning, n.unit, n.defined];
            assert!(
                !cells.iter().any(|c| c.contains('|')),
                "'|' breaks the table: {n:?}"
            );
        }
    }
}

/// The backticked items of one table cell: "`a`, `b`" → ["a", "b"].
fn items(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

#[test]
fn documented_rendering_rules_hold() {
    let section = &DOC[DOC.find("How a formula is shown:").unwrap()..];
    let rows = section
        .lines()
        .skip_while(|l| !l.starts_with("| `"))
        .take_while(|l| l.starts_with('|'));
    let physics = PhysicsScope::new(&Params::REFERENCE).unwrap();
    let values = |name: &str| match physics.lookup(name) {
        Some(Lookup::Value(value)) => Some(value),
        _ => None,
    };
    let mut checked = 0;
    for row in rows {
        let cells: Vec<&str> = row.trim_matches('|').split(" | ").collect();
        let (written, symbolic, substituted) = (items(cells[0]), items(cells[1]), items(cells[2]));
        assert_eq!(written.len(), symbolic.len(), "{row}");
        for (i, input) in written.iter().enumerate() {
            let expr = Expr::parse(input).unwrap();
            assert_eq!(
                pretty::write(&expr, Style::Symbolic).as_deref(),
                Some(symbolic[i]),
                "{row}"
            );
            if let Some(expected) = substituted.get(i) {
                let shown = pretty::write(&expr, Style::Substituted(&values));
                assert_eq!(shown.as_deref(), Some(*expected), "{row}");
            }
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} rules found");
}

#[test]
fn good_fixtures_load_sorted_by_order_then_id() {
    let lessons = load_fixtures("good").unwrap_or_else(|problems| panic!("{}", listed(&problems)));
    let ids: Vec<&str> = lessons.iter().map(|l| l.id.as_str()).collect();
    assert_eq!(ids, ["first", "second", "bicycle"]);
}

#[test]
fn an_expression_for_c_makes_the_system_critically_damped() {
    let lessons = load_fixtures("good").unwrap();
    let lesson = &lessons[1];
    assert_eq!(lesson.start.params().c, 4.0);
    assert_eq!(lesson.inputs.parameters()[1].start, "2*sqrt(k*m)");
    let zeta = &lesson.steps[0].render(&lesson.start)[0];
    assert_eq!(zeta.symbolic, "ζ = c/c_cr");
    assert_eq!(zeta.value, Ok("1.000".to_string()));
    assert_eq!(lesson.start.physics().regime().name(), "critically damped");
}

#[test]
fn every_broken_fixture_is_reported_at_its_place() {
    let problems = load_fixtures("broken").expect_err("the broken fixtures must not load");
    let prefix = format!("{FIXTURES}/broken/");
    let shown: Vec<String> = problems
        .iter()
        .map(|p| p.to_string().replace(&prefix, ""))
        .collect();
    let expected = [
        "assumption-broken.toml:8:11: at the starting parameters: the step assumes ζ > 1 (overdamped), but ζ = 0.125",
        "assumption-broken.toml:8:11: with preset 'c = 2': the step assumes ζ > 1 (overdamped), but ζ = 0.500",
        "assumption-broken.toml:21:18: unexpected character '>'",
        "bad-formula.toml:10:9: the left side of '=' must be a name, e.g. omega_d = omega_n*sqrt(1 - zeta^2)",
        "bad-formula.toml:13:36: missing 2 ')', the innermost for '('",
        "bad-id.toml:2:6: id 'Bad Id' must be lowercase letters, digits and '-'",
        "bad-param.toml:6:13: c: unknown name 'kk'",
        "bad-preset.toml:11:5: preset 'no spring': k must be greater than 0 (without a spring the damping ratio is undefined), got 0",
        "bad-tolerance.toml:18:13: tolerance must be greater than 0, got 0",
        "bad-toml.toml:3:27: invalid basic string, expected `\"`",
        "duplicate-id-b.toml:2:6: duplicate id 'twin': duplicate-id-a.toml:2:6 uses it too",
        "equivalent-not-a-system.toml:46:5: k_eq = k*(l/2)^2 + m*g*l must be greater than 0, got −2.69",
        "exercise-ids.toml:20:6: duplicate exercise id 'natural-frequency': 10:6 uses it too",
        "exercise-ids.toml:29:6: exercise id 'Third Exercise' must be lowercase letters, digits and '-'",
        "formula-not-given.toml:12:10: a formula exercise's answer may use only the names the question gives (m, c, k, x0, v0): 'omega_n' is not one; add it to `given` or write it out",
        "formula-not-given.toml:16:10: a formula exercise's mistake may use only the names the question gives (m, c, k, x0, v0): 'omega_n' is not one; add it to `given` or write it out",
        "goal-bracket.toml:54:11: the bracket must be [low, high] with low < high, got [70, 1]",
        "goal-bracket.toml:61:11: the bracket's ends must be finite numbers, got [1, inf]",
        "goal-bracket.toml:68:11: the bracket needs two numbers [low, high], got 1",
        "goal-equation.toml:53:13: the equation needs exactly one '=' (lhs = rhs), found 0",
        "goal-equation.toml:60:29: the equation needs exactly one '=' (lhs = rhs), found 2",
        "goal-equation.toml:67:13: unknown function 'envv'",
        "goal-name.toml:51:8: 'c' is a parameter of the model: a goal needs a name of its own",
        "goal-name.toml:60:22: 'c_three' is a goal: an equation cannot use the goals",
        "goal-no-sign-change.toml:54:11: at the starting parameters: no c between 30 and 70 N·s/m makes env(3) = 0.0035: lhs − rhs is −2.812e−3 at c = 30 and −3.499e−3 at c = 70, the same sign",
        "goal-unknown.toml:52:11: the unknown 'q' is not a parameter of the model (m, l, k, g, c, theta0, theta_dot0)",
        "missing-exercise.toml:2:6: lesson 'missing-exercise' has no exercise: give at least one step a [steps.exercise]",
        "missing-id.toml:1:1: missing field `id`",
        "model-and-params.toml:8:1: a lesson has either [params] (a theory lesson) or [model] (an example lesson), not both",
        "model-bad-mapping.toml:46:20: k_eq: unknown name 'gg': the mapping may use only the model's parameters (m, l, k, g, c, theta0, theta_dot0)",
        "model-bad-names.toml:44:8: parameter 'l' is declared twice",
        "model-bad-names.toml:48:8: 'zeta' is a name zeta computes for the equivalent system and cannot be a parameter",
        "model-bad-names.toml:52:8: '2x' is not a valid name (use letters, digits and _, not starting with a digit)",
        "model-no-params.toml:5:1: the model needs at least one parameter: add a [[model.params]] table",
        "no-steps.toml:4:9: a lesson needs at least one step",
        "plot-needs-kind.toml:59:8: plot 'simulation' shows a mechanism: it needs a [model] with kind = \"spring-pendulum\" or \"bicycle-suspension\"",
        "plot-needs-model.toml:8:8: plot 'animation' shows a mechanism: it needs a [model] with kind = \"spring-pendulum\" or \"bicycle-suspension\"",
        "plot-option-range.toml:10:8: band must be greater than 0, got −0.1",
        "plot-option-range.toml:11:8: span must be greater than 0, got 0",
        "preset-division.toml:14:10: with preset 'c = 8': division by zero",
        "preset-not-a-parameter.toml:63:1: preset 'swing less': 'theta' is not a parameter of this lesson (m, l, k, g, c, theta0, theta_dot0)",
        "preset-theory-name.toml:11:1: preset 'longer': 'l' is not a parameter of this lesson (m, c, k, x0, v0)",
        "record-missing.toml:4:10: the record data/none.csv does not exist",
        "record-outside.toml:4:10: record '../good/data.csv' must be a relative path inside the lesson folder, e.g. \"data/lab-decay.csv\"",
        "record-plot-without-record.toml:8:8: plot 'record' shows a measured record: the lesson needs record = \"data/….csv\"",
        "simulation-goal-other-kind.toml:48:26: env_nl(t) exists only in a spring-pendulum lesson (model.kind = \"spring-pendulum\")",
        "simulation-in-theory.toml:10:14: theta_nl(t) exists only in a spring-pendulum lesson (model.kind = \"spring-pendulum\")",
        "simulation-other-kind.toml:50:23: theta_nl(t) exists only in a spring-pendulum lesson (model.kind = \"spring-pendulum\")",
        "simulation-other-kind.toml:55:9: alpha_nl(t) exists only in a spring-pendulum lesson (model.kind = \"spring-pendulum\")",
        "target-bounds.toml:61:1: a target needs exactly one of at_most and at_least, found both",
        "target-bounds.toml:67:1: a target needs exactly one of at_most and at_least, found neither",
        "target-bounds.toml:73:9: unknown function 'envv'",
        "too-many-hints.toml:18:24: too many hints: at most 2, found 3",
        "too-many-presets.toml:46:8: too many presets: at most 9 (the keys 1 to 9 apply them), found 10",
        "undefined-at-start.toml:13:8: at the starting parameters: ωd is undefined: the motion does not oscillate (ζ ≥ 1)",
        "unknown-check.toml:8:11: unknown variant `energy_balance`, expected one of `characteristic_equation`, `equation_of_motion`, `initial_conditions`, `constants`",
        "unknown-field.toml:8:1: unknown field `colour`, expected one of `title`, `text`, `formulas`, `after`, `checks`, `targets`, `plot`, `plot_options`, `presets`, `exercise`, `assumes`",
        "unknown-name.toml:10:36: unknown name 'zetaa'",
        "unknown-plot.toml:8:8: unknown variant `spectrum`, expected one of `response`, `overlay`, `phase`, `roots`, `energy`, `simulation`, `animation`, `record`",
        "wrong-version.toml:1:18: format_version 2 is not supported: this zeta reads format_version 1",
    ];
    assert_eq!(shown, expected);
}

#[test]
fn a_folder_without_lessons_is_a_problem() {
    let problems = zeta::lesson_folder::load_dir(Path::new(FIXTURES)).unwrap_err();
    assert_eq!(problems.len(), 1);
    assert!(
        problems[0]
            .to_string()
            .ends_with("no lesson files (*.toml) in this folder")
    );
}

/// Runs the zeta binary with `args`.
fn zeta(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_zeta"))
        .args(args)
        .output()
        .expect("the zeta binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn check_lessons_passes_a_good_folder_and_the_built_in_lessons() {
    let good = format!("{FIXTURES}/good");
    let output = zeta(&["check-lessons", &good]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    assert_eq!(text(&output.stdout), "3 lessons, 3 steps: no problems\n");
    assert_eq!(text(&output.stderr), "");

    let built_in = zeta(&["check-lessons"]);
    assert_eq!(
        built_in.status.code(),
        Some(0),
        "{}",
        text(&built_in.stderr)
    );
    assert!(text(&built_in.stdout).ends_with("steps: no problems\n"));
}

#[test]
fn check_lessons_looks_for_an_answer_on_earlier_steps_and_at_other_presets() {
    let output = zeta(&["check-lessons", &format!("{FIXTURES}/giveaway-elsewhere")]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(text(&output.stdout), "");
    let stderr = text(&output.stderr).replace(FIXTURES, "");
    assert_eq!(
        stderr,
        "/giveaway-elsewhere/answer-elsewhere.toml:25:10: at step 1 (with preset 'stiffer'), the frame shows the answer of exercise 'which-c' at the starting parameters before it is earned: s damper is 1.32 N·s/m.\n\
         /giveaway-elsewhere/answer-elsewhere.toml:44:10: at step 1 (with preset 'stiffer'), the frame shows the answer of exercise 'four-k' at the starting parameters before it is earned: kg││ζ = 0.062  underdamped\n\
         /giveaway-elsewhere/answer-elsewhere.toml:44:10: with preset 'k = 160', the frame shows the answer of exercise 'four-k' at the starting parameters before it is earned: kg││ζ = 0.062  underdamped\n\
         zeta: 3 problems in the lesson files\n"
    );
}

#[test]
fn check_lessons_looks_for_an_answer_on_later_steps_too() {
    // Step 2's prose quotes step 1's answer; its preset moves the live
    // answer, so the masking no longer hides the quoted number.
    assert_eq!(
        refusal("later-step"),
        "/later-step/answer-on-a-later-step.toml:17:10: at step 2 (with preset 'k = 160'), the frame shows the answer of exercise 'which-c' at the starting parameters before it is earned: ast step is 1.32 N·s/m; a\n\
         zeta: 1 problem in the lesson files\n"
    );
}

#[test]
fn check_lessons_refuses_hints_messages_and_summaries_that_give_the_answer_and_near_mistakes() {
    assert_eq!(
        refusal("leaks"),
        "/leaks/hint.toml:17:17: a hint of step 1 shows the answer of exercise 'zeta' at the starting parameters: 0.591\n\
         /leaks/message.toml:17:30: a mistake's message of step 1 gives the answer of exercise 'omega-n' away at the starting parameters: '√(k/m)', typed, is graded right\n\
         /leaks/mistake-near.toml:20:10: at the starting parameters: this mistake lies within 3 × the 1 % tolerance of the answer (0.67523 against 0.67314, 0.31 % apart): typed, it may be graded right and its message never told; tighten the tolerance or choose values that tell them apart\n\
         /leaks/summary.toml:4:63: the summary shows the answer of exercise 'c-cr' at the starting parameters: 4.000\n\
         zeta: 4 problems in the lesson files\n"
    );
    // The same kinds of text, stopping short of the answer, pass.
    let control = format!("{FIXTURES}/leaks-control");
    let output = zeta(&["check-lessons", &control]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    assert_eq!(text(&output.stdout), "1 lesson, 1 step: no problems\n");
}

#[test]
fn check_lessons_refuses_a_frame_that_shows_an_open_answer() {
    let output = zeta(&["check-lessons", &format!("{FIXTURES}/giveaway")]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(text(&output.stdout), "");
    let stderr = text(&output.stderr).replace(FIXTURES, "");
    assert_eq!(
        stderr,
        "/giveaway/answer-on-screen.toml:15:10: at the starting parameters, the frame shows the answer of exercise 'sixteenth' before it is earned: │▸ c   0.25\nzeta: 1 problem in the lesson files\n"
    );
}

/// What `zeta check-lessons` says of the fixture `folder` it refuses
/// (exit 2, nothing on stdout), with the fixtures' path left out.
fn refusal(folder: &str) -> String {
    let output = zeta(&["check-lessons", &format!("{FIXTURES}/{folder}")]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(text(&output.stdout), "");
    text(&output.stderr).replace(FIXTURES, "")
}

#[test]
fn check_lessons_looks_at_every_plot_of_the_step() {
    // ẍ(0) = −90 m/s² is a tick of the roots plot only, not of the step's x(t).
    assert_eq!(
        refusal("giveaway-plot"),
        "/giveaway-plot/answer-on-a-plot.toml:13:10: at the starting parameters, plot 'roots', the frame shows the answer of exercise 'start-acceleration' before it is earned: 10  -100   -90   -80    -70   -6\nzeta: 1 problem in the lesson files\n"
    );
}

#[test]
fn check_lessons_lists_every_problem_and_exits_2() {
    let broken = format!("{FIXTURES}/broken");
    let output = zeta(&["check-lessons", &broken]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(text(&output.stdout), "");
    let stderr = text(&output.stderr);
    let lines: Vec<&str> = stderr.lines().collect();
    let expected = load_fixtures("broken").unwrap_err();
    assert_eq!(lines.len(), expected.len() + 1, "{stderr}");
    for (line, problem) in lines.iter().zip(&expected) {
        assert_eq!(*line, problem.to_string());
    }
    assert_eq!(
        lines[expected.len()],
        format!("zeta: {} problems in the lesson files", expected.len())
    );
}

#[test]
fn lessons_lists_id_steps_and_title_and_honours_the_lessons_option() {
    let good = format!("{FIXTURES}/good");
    let output = zeta(&["--lessons", &good, "lessons"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    assert_eq!(
        text(&output.stdout),
        "first    1 step  Listed first: order 1\nsecond   1 step  Listed second: order 2\nbicycle  1 step  Listed third: a bicycle suspension\n"
    );
}

#[test]
fn lessons_json_is_an_array_with_id_title_and_step_count() {
    let output = zeta(&["lessons", "--json"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let listed: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let lessons = common::lessons();
    let array = listed.as_array().expect("an array");
    assert_eq!(array.len(), lessons.len());
    for (entry, lesson) in array.iter().zip(&lessons) {
        assert_eq!(entry["id"], lesson.id.as_str());
        assert_eq!(entry["title"], lesson.title.as_str());
        assert_eq!(entry["steps"], lesson.steps.len());
        assert_eq!(entry["order"], lesson.order);
        assert_eq!(entry["summary"], lesson.summary.as_str());
    }
}

#[test]
fn lessons_from_a_broken_folder_exit_2_with_the_problems() {
    let broken = format!("{FIXTURES}/broken");
    let output = zeta(&["lessons", "--lessons", &broken]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(text(&output.stdout), "");
    assert!(text(&output.stderr).contains("unknown-name.toml:10:36: unknown name 'zetaa'"));
}

#[test]
fn reusing_goals_after_a_change_gives_the_same_setting_as_solving_afresh() {
    let lessons = common::lessons();
    let pendulum = lessons
        .iter()
        .find(|l| l.id == "spring-pendulum")
        .expect("the pendulum lesson");
    let inputs = &pendulum.inputs;
    let start = inputs.start_texts();
    let before = inputs.resolve(&start).expect("the start resolves");
    let names = inputs.names();
    for (name, text) in [("c", "12"), ("m", "2.2"), ("theta0", "0.3")] {
        let mut texts = start.clone();
        texts[names.iter().position(|&n| n == name).unwrap()] = text.to_string();
        let reused = inputs.resolve_after(&texts, Some(&before)).unwrap();
        assert_eq!(
            reused,
            inputs.resolve(&texts).unwrap(),
            "after changing {name}"
        );
    }
    // Changing the unknown keeps the design goals; changing m moves them.
    let mut texts = start.clone();
    texts[names.iter().position(|&n| n == "m").unwrap()] = "2.2".to_string();
    let moved = inputs.resolve(&texts).unwrap();
    assert_ne!(moved.goals()[0].value, before.goals()[0].value);
}

#[test]
fn opening_checks_the_start_and_check_lessons_checks_every_preset() {
    use zeta::lesson::source::Source;
    use zeta::lesson::validate::Depth;
    // The quick check opens the same lessons as the full one.
    assert_eq!(
        zeta::lesson_folder::open_from(None),
        loader::load_embedded()
    );
    // A preset that divides by zero: only the full check evaluates it.
    let path = Path::new(FIXTURES).join("broken/preset-division.toml");
    let source = Source::new(
        "preset-division.toml".to_string(),
        std::fs::read_to_string(path).unwrap(),
    );
    let full = loader::load_checked(std::slice::from_ref(&source), Depth::Full).unwrap_err();
    assert!(
        full.iter().any(|p| p.message.contains("preset")),
        "{}",
        listed(&full)
    );
    assert!(loader::load_checked(&[source], Depth::AtStart).is_ok());
}

/// The problems `zeta check-lessons DIR` prints, with DIR left out, and
/// its exit status.
fn check_lessons_in(dir: &Path) -> (Option<i32>, Vec<String>) {
    let output = zeta(&["check-lessons", &dir.display().to_string()]);
    if output.status.code() != Some(0) {
        assert_eq!(text(&output.stdout), "", "nothing on stdout");
    }
    let prefix = format!("{}/", dir.display());
    let lines = text(&output.stderr)
        .lines()
        .map(|line| line.replace(&prefix, ""))
        .collect();
    (output.status.code(), lines)
}

#[test]
fn value_and_encoding_problems_are_reported_once_at_their_place() {
    let cases = [
        (
            "value-problems",
            vec![
                "long-answer.toml:32:10: the expression is too long (301 characters; at most 256)",
                "nan-mass.toml:9:5: m must be a finite number",
                "zeta: 2 problems in the lesson files",
            ],
        ),
        (
            "not-utf8",
            vec![
                "latin-1.toml:3:24: the file is not UTF-8 text: byte 0xE9 here is not valid UTF-8 (save the file as UTF-8)",
                "zeta: 1 problem in the lesson files",
            ],
        ),
    ];
    for (folder, expected) in cases {
        let (status, lines) = check_lessons_in(&Path::new(FIXTURES).join(folder));
        assert_eq!(status, Some(2), "{folder}");
        assert_eq!(lines, expected, "{folder}");
    }
}

#[test]
fn a_lesson_file_over_the_size_cap_is_refused_unread() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let good = std::fs::read(Path::new(FIXTURES).join("good/a-first.toml")).expect("a lesson");
    let mut big = good.clone();
    big.resize(zeta::lesson::source::MAX_BYTES as usize + 1, b'\n');
    std::fs::write(dir.path().join("big.toml"), &big).expect("written");
    std::fs::write(dir.path().join("good.toml"), &good).expect("written");
    let (status, lines) = check_lessons_in(dir.path());
    assert_eq!(status, Some(2));
    assert_eq!(
        lines,
        [
            "big.toml: the file is 1000001 bytes; a lesson file may be at most 1000000 bytes (1 MB)",
            "zeta: 1 problem in the lesson files",
        ]
    );
    // At the cap exactly, the same file is a lesson.
    big.truncate(zeta::lesson::source::MAX_BYTES as usize);
    std::fs::write(dir.path().join("big.toml"), &big).expect("written");
    std::fs::remove_file(dir.path().join("good.toml")).expect("removed");
    assert_eq!(check_lessons_in(dir.path()).0, Some(0));
}

#[cfg(unix)]
#[test]
fn entries_that_are_not_lesson_files_are_reported_not_skipped() {
    use std::os::unix::fs::symlink;
    let dir = tempfile::tempdir().expect("a temporary directory");
    let at = |name: &str| dir.path().join(name);
    std::fs::copy(Path::new(FIXTURES).join("good/a-first.toml"), at("a.toml")).expect("copied");
    symlink(at("nowhere.txt"), at("dangling.toml")).expect("a symbolic link");
    symlink(at("loop-b.toml"), at("loop-a.toml")).expect("a symbolic link");
    symlink(at("loop-a.toml"), at("loop-b.toml")).expect("a symbolic link");
    symlink(at("a.toml"), at("linked.toml")).expect("a symbolic link");
    std::fs::create_dir(at("folder.toml")).expect("a folder");
    let fifo = std::process::Command::new("mkfifo")
        .arg(at("pipe.toml"))
        .status()
        .expect("mkfifo runs");
    assert!(fifo.success());
    let (status, lines) = check_lessons_in(dir.path());
    assert_eq!(status, Some(2));
    assert_eq!(lines.len(), 6, "{lines:#?}");
    assert_eq!(
        lines[0],
        "dangling.toml: is a symbolic link to nothing: its target does not exist"
    );
    assert_eq!(lines[1], "folder.toml: is a folder, not a lesson file");
    for (line, name) in lines[2..4].iter().zip(["loop-a.toml", "loop-b.toml"]) {
        assert!(
            line.starts_with(&format!(
                "{name}: is a symbolic link that cannot be followed (a loop?): "
            )),
            "{line}"
        );
    }
    assert_eq!(
        lines[4],
        "pipe.toml: is not a regular file (a FIFO, socket or device), so it is not read"
    );
    assert_eq!(lines[5], "zeta: 5 problems in the lesson files");
}

#[test]
fn every_built_in_exercise_has_an_id_names_a_likely_mistake_and_four_ask_for_a_formula() {
    let lessons = common::lessons();
    let exercises: Vec<(&Lesson, &Exercise)> = lessons
        .iter()
        .flat_map(|l| {
            l.steps
                .iter()
                .filter_map(move |s| Some((l, s.exercise.as_ref()?)))
        })
        .collect();
    assert!(exercises.len() >= 22);
    for (lesson, exercise) in &exercises {
        let name = format!("{}: {}", lesson.id, exercise.question);
        assert!(exercise.id.is_some(), "{name} has no id");
        assert!(!exercise.mistakes.is_empty(), "{name} names no mistake");
    }
    let formulas = exercises.iter().filter(|(_, e)| e.formula).count();
    assert!(formulas >= 4, "{formulas} formula exercises");
}

/// A hint stops short of the answer: no part of it (the whole, or a piece
/// between `=`, `:`, `;` and `,`), typed as the answer, is graded right.
#[test]
fn no_built_in_hint_can_be_typed_as_the_answer() {
    let lessons = common::lessons();
    for lesson in &lessons {
        for step in &lesson.steps {
            let Some(exercise) = &step.exercise else {
                continue;
            };
            let scope = step.scope(&lesson.start);
            for hint in &exercise.hints {
                let pieces = hint.split(['=', ':', ';', ',']).chain([hint.as_str()]);
                for piece in pieces {
                    let typed = piece.trim().trim_end_matches('.');
                    assert_ne!(
                        exercise.grade(typed, &scope),
                        Grade::Right,
                        "{}/{}: the hint {hint:?} gives the answer {typed:?}",
                        lesson.id,
                        exercise.id.as_deref().unwrap_or_default()
                    );
                }
            }
        }
    }
}

/// The spellings of `value` a text may quote: two significant digits and
/// three decimals (0.96 and 0.962 for 0.9615).
fn quoted_spellings(value: f64) -> [String; 2] {
    let magnitude = value.abs().log10().floor() as i32;
    let significant = usize::try_from(1 - magnitude).unwrap_or(0);
    [
        format!("{:.*}", significant, value.abs()),
        format!("{:.3}", value.abs()),
    ]
}

/// Whether `text` names the values its numbers hold for: "with the
/// starting values", "with the tutorial's data", or a setting written
/// out ("at c = 10", "for k = 40", "With v0 = −10").
fn names_its_values(text: &str) -> bool {
    let lower = text.to_lowercase();
    if ["starting values", "tutorial's data", "with its data"]
        .iter()
        .any(|phrase| lower.contains(phrase))
    {
        return true;
    }
    let words: Vec<&str> = lower.split_whitespace().collect();
    words
        .windows(3)
        .any(|w| ["at", "for", "with"].contains(&w[0]) && w[2] == "=")
}

/// An exercise graded at the live values may quote its answer at the
/// starting values in its explanation only saying so: a student who
/// changed the parameters reads another number in the readouts.
#[test]
fn a_live_graded_explanation_says_which_values_its_numbers_are_for() {
    let lessons = loader::load_embedded().unwrap();
    for lesson in &lessons {
        for step in &lesson.steps {
            let Some(exercise) = step.exercise.as_ref().filter(|e| !e.at_start && !e.formula)
            else {
                continue;
            };
            let Ok(value) = exercise.expected(&step.scope(&lesson.start)) else {
                continue;
            };
            let quotes = quoted_spellings(value)
                .iter()
                .any(|spelt| exercise.explanation.contains(spelt.as_str()));
            assert!(
                !quotes || names_its_values(&exercise.explanation),
                "{}/{}: {:?}",
                lesson.id,
                exercise.id.as_deref().unwrap_or_default(),
                exercise.explanation
            );
        }
    }
}

#[test]
fn every_built_in_exercise_is_answerable_from_what_it_gives_and_only_from_that() {
    let lessons = common::lessons();
    for lesson in &lessons {
        for step in lesson.steps.iter() {
            let Some(exercise) = &step.exercise else {
                continue;
            };
            let scope = step.scope(&lesson.start);
            let expected = exercise.expected(&scope).unwrap();
            let name = format!("{}/{}", lesson.id, exercise.id.as_deref().unwrap());
            let uses_only_given = exercise
                .answer
                .variables()
                .iter()
                .all(|v| exercise.given.contains(v));
            let typed = exercise.answer.source();
            if exercise.formula || uses_only_given {
                assert_eq!(
                    exercise.grade(typed, &scope),
                    Grade::Right,
                    "{name}: {typed}"
                );
            } else {
                let grade = exercise.grade(typed, &scope);
                assert!(
                    matches!(&grade, Grade::Invalid(why) if why.contains("work it out from") || why.contains(": use only ")),
                    "{name}: {typed} gives {grade:?}"
                );
            }
            if !exercise.formula {
                let number = format!("{expected:e}");
                assert_eq!(exercise.grade(&number, &scope), Grade::Right, "{name}");
            }
            for mistake in &exercise.mistakes {
                let Grade::Wrong(why) = exercise.grade(mistake.answer.source(), &scope) else {
                    continue;
                };
                assert!(
                    why.ends_with(&mistake.say) || !uses_names_given(&mistake.answer, exercise),
                    "{name}: {why}"
                );
            }
        }
    }
}

/// Whether `expr` uses only the names `exercise` gives.
fn uses_names_given(expr: &Expr, exercise: &Exercise) -> bool {
    expr.variables().iter().all(|v| exercise.given.contains(v))
}

#[test]
fn the_wheels_messages_name_its_coordinate_y() {
    let lesson = built_in("bicycle-suspension");
    let mut texts = lesson.inputs.start_texts();
    let c1 = lesson
        .inputs
        .names()
        .iter()
        .position(|n| *n == "c1")
        .unwrap();
    texts[c1] = "800".to_string();
    let setting = lesson.inputs.resolve(&texts).unwrap();
    assert_eq!(
        setting.lookup("overshoot"),
        Some(Lookup::Undefined(
            "overshoot is undefined: y never crosses 0".to_string()
        ))
    );
}

/// A substituted line or a value as typed: `−` as `-`, `·` as `*`, `e−4` as `e-4`.
fn typed(shown: &str) -> String {
    shown.replace('−', "-").replace('·', "*")
}

#[test]
fn every_substituted_line_of_the_built_in_lessons_gives_the_value_beside_it() {
    let lessons = common::lessons();
    let mut checked = 0;
    for lesson in &lessons {
        for step in &lesson.steps {
            for formula in step.render(&lesson.start) {
                let (Some(substituted), Ok(value)) = (&formula.substituted, &formula.value) else {
                    continue;
                };
                // Only plain arithmetic on numbers: a line with a function,
                // a ± term or a name left in is read by the student, not here.
                let Ok(line) = Expr::parse(&typed(substituted)) else {
                    continue;
                };
                let Ok(from_line) = line.eval(&Vec::<(String, f64)>::new().as_slice()) else {
                    continue;
                };
                let number = typed(value.split(' ').next().unwrap());
                let Ok(shown) = number.parse::<f64>() else {
                    continue;
                };
                // Half a unit of the last digit shown (4 significant digits
                // in e-notation), and the substituted values' own rounding.
                let last_digit = match number.split_once('e') {
                    Some(_) => 1e-3 * shown.abs(),
                    None => {
                        10f64.powi(-(number.split_once('.').map_or(0, |(_, d)| d.len()) as i32))
                    }
                };
                assert!(
                    (from_line - shown).abs() <= 0.5 * last_digit + 1e-3 * from_line.abs(),
                    "{}: {} = {substituted} = {from_line}, shown as {value}",
                    lesson.id,
                    formula.symbolic
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 50, "only {checked} lines checked");
}

/// The text of `zeta render` for `lesson`'s step `step`.
fn rendered_step(lesson: &str, step: &str) -> String {
    let output = zeta(&[
        "render", "--lesson", lesson, "--step", step, "--width", "120", "--height", "60",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    text(&output.stdout)
}

#[test]
fn the_wheels_checks_and_animation_name_its_coordinate_y() {
    let checks = rendered_step("bicycle-suspension", "2");
    assert!(checks.contains("✓ m·ÿ + c·ẏ + k·y = 0"), "{checks}");
    assert!(checks.contains("✓ y(0) = y0, ẏ(0) = v0"), "{checks}");
    let animation = rendered_step("bicycle-suspension", "6");
    assert!(animation.contains("height [m]"), "{animation}");
    for frame in [&checks, &animation] {
        for x in ["ẍ", "ẋ", "x(0)", "x [m]"] {
            assert!(!frame.contains(x), "{x} in\n{frame}");
        }
    }
}

#[test]
fn the_pendulums_checks_name_its_coordinate_theta() {
    let checks = rendered_step("spring-pendulum", "4");
    assert!(checks.contains("✓ m·θ̈ + c·θ̇ + k·θ = 0"), "{checks}");
    assert!(checks.contains("✓ θ(0) = θ0, θ̇(0) = θ̇0"), "{checks}");
    let marked = checks
        .lines()
        .filter(|line| line.contains('✓') || line.contains('✗'));
    for line in marked {
        assert!(!line.contains("ẍ") && !line.contains("x(0)"), "{line}");
    }
}

#[test]
fn the_wheels_y_is_the_exact_response_and_its_formulas_use_it() {
    let wheel = built_in("bicycle-suspension");
    let scope = wheel.steps[0].scope(&wheel.start);
    let y = scope.evaluate_str("y(0.004)").unwrap();
    assert_eq!(y, scope.evaluate_str("x(0.004)").unwrap());
    assert!(y < 0.0, "the wheel starts by compressing: {y}");
    let theory = built_in("underdamped");
    let theory_scope = theory.steps[0].scope(&theory.start);
    assert!(theory_scope.evaluate_str("y(0.004)").is_err());
    for step in ["4", "5"] {
        let frame = rendered_step("bicycle-suspension", step);
        assert!(frame.contains("y(t_p)"), "{frame}");
        assert!(!frame.contains("x(t"), "{frame}");
    }
}

#[test]
fn documented_vary_draws_and_templates_show_as_documented() {
    let lesson = documented_lesson(0);
    let key = zeta::draw::Key::practice("ana");
    let drawn = zeta::draw::draw(&lesson, &key, 0).expect("the example draws");
    let texts = drawn.inputs.start_texts();
    let said = format!(
        "m = {}, c = {}, k = {} (x0 and v0",
        texts[0], texts[1], texts[2]
    );
    assert!(DOC.contains(&said), "the doc should say {said}");
    assert_eq!(texts[3..], lesson.inputs.start_texts()[3..]);
    let omega_d = drawn.steps[0].render(&drawn.start)[0]
        .value
        .clone()
        .unwrap();
    assert!(DOC.contains(&format!("ωd = {omega_d}")), "{omega_d}");
    let last = |lesson: &Lesson| {
        lesson.steps[0]
            .text
            .trim_end()
            .lines()
            .last()
            .unwrap()
            .to_string()
    };
    let yours = format!(
        "The lesson's damper is c = 0.5 N·s/m; yours is c = {} N·s/m",
        texts[1]
    );
    assert_eq!(last(&drawn), format!("{yours}."));
    assert!(
        DOC.contains(&format!("reads \"{}", &yours[..40])),
        "{yours}"
    );
    assert_eq!(last(&lesson), "The lesson's damper is c = 0.5 N·s/m.");
}

/// A lesson folder whose lesson shows the record `data/rec.csv`, made by
/// `make` (given the path it must create), and what check-lessons says.
#[cfg(unix)]
fn check_record(make: impl FnOnce(&Path, &Path)) -> (Option<i32>, Vec<String>) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let lessons = dir.path().join("lessons");
    std::fs::create_dir_all(lessons.join("data")).expect("a data folder");
    let lesson = std::fs::read_to_string(Path::new(FIXTURES).join("broken/record-missing.toml"))
        .expect("the fixture")
        .replace("data/none.csv", "data/rec.csv")
        .replace("record-missing", "record-here");
    std::fs::write(lessons.join("lab.toml"), lesson).expect("written");
    make(&lessons.join("data/rec.csv"), dir.path());
    check_lessons_in(&lessons)
}

#[cfg(unix)]
fn decay_rows() -> String {
    (0..400)
        .map(|i| {
            let t = f64::from(i) / 50.0;
            format!("{t},{}\n", (-0.1 * t).exp() * (5.0 * t).cos())
        })
        .collect()
}

#[cfg(unix)]
#[test]
fn a_record_that_is_a_device_a_fifo_or_a_link_out_of_the_folder_is_refused_unread() {
    use std::os::unix::fs::symlink;
    let (status, lines) = check_record(|rec, _| symlink("/dev/zero", rec).expect("a link"));
    assert_eq!(status, Some(2));
    assert_eq!(
        lines[0],
        "lab.toml:4:10: the record data/rec.csv is a symbolic link that leads outside the lesson folder; copy the file into the folder"
    );
    let (status, lines) = check_record(|rec, _| {
        let made = std::process::Command::new("mkfifo").arg(rec).status();
        assert!(made.expect("mkfifo runs").success());
    });
    assert_eq!(status, Some(2));
    assert_eq!(
        lines[0],
        "lab.toml:4:10: the record data/rec.csv is not a regular file (a FIFO, socket or device), so it is not read"
    );
    let (status, lines) = check_record(|rec, outside| {
        std::fs::write(outside.join("secret.csv"), decay_rows()).expect("written");
        symlink(outside.join("secret.csv"), rec).expect("a link");
    });
    assert_eq!(status, Some(2));
    assert!(
        lines[0].contains("leads outside the lesson folder"),
        "{lines:?}"
    );
    // A link that stays inside the folder is read.
    let (status, lines) = check_record(|rec, _| {
        let real = rec.with_file_name("real.csv");
        std::fs::write(&real, decay_rows()).expect("written");
        symlink(&real, rec).expect("a link");
    });
    assert_eq!(status, Some(0), "{lines:?}");
}

#[test]
fn vary_and_template_problems_and_an_undrawable_lesson_are_refused_at_their_place() {
    let (status, lines) = check_lessons_in(&Path::new(FIXTURES).join("vary-problems"));
    assert_eq!(status, Some(2));
    assert_eq!(
        lines,
        [
            "template.toml:13:10: {nosuch}: unknown name 'nosuch'",
            "vary.toml:6:5: [vary] m: from (0.2) must not be above to (0.1)",
            "vary.toml:7:1: [vary]: 'q' is not a parameter of this lesson (m, c, k, x0, v0)",
            "vary.toml:8:5: [vary] c: a formula may use only the lesson's parameters (m, c, k, x0, v0), not 'mass'",
            "vary.toml:9:1: record = \"mystery\" draws the lesson's record: the lesson has no record",
            "vary.toml:11:1: the step's text, column 28: a '{' without its '}' (write {{ for a brace)",
            "vary.toml:23:7: a '{' without its '}' (write {{ for a brace)",
            "zeta: 7 problems in the lesson files",
        ]
    );
    let (status, lines) = check_lessons_in(&Path::new(FIXTURES).join("undrawable"));
    assert_eq!(status, Some(2));
    assert_eq!(
        lines,
        [
            "overdamped.toml:8:1: [vary]: no draw of the 64 tried for student check-1 keeps the lesson sound; the last: step 1 assumes ζ > 1 (overdamped); at the start ζ = 0.250",
            "zeta: 1 problem in the lesson files",
        ]
    );
}

#[test]
fn presets_past_the_nine_keys_are_one_problem_and_are_not_evaluated() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let fixture = std::fs::read_to_string(Path::new(FIXTURES).join("broken/too-many-presets.toml"))
        .expect("the fixture");
    let (head, exercise) = fixture.split_at(fixture.find("[steps.exercise]").expect("an exercise"));
    let head = &head[..head.find("[[steps.presets]]").expect("a preset")];
    // 800 presets, each of which would fail if it were evaluated.
    let presets: String = (1..=800)
        .map(|n| format!("[[steps.presets]]\nname = \"preset {n}\"\nm = \"1/(c - c)\"\n\n"))
        .collect();
    let text = format!("{head}{presets}{exercise}");
    std::fs::write(dir.path().join("many.toml"), text).expect("written");
    let (status, lines) = check_lessons_in(dir.path());
    assert_eq!(status, Some(2));
    let problems: Vec<&String> = lines.iter().filter(|l| l.contains("preset")).collect();
    // The nine the keys reach are checked (each fails), then one line for the rest.
    assert_eq!(problems.len(), 10, "{lines:#?}");
    for (n, problem) in problems[..9].iter().enumerate() {
        let name = format!("preset 'preset {}': m: division by zero", n + 1);
        assert!(problem.ends_with(&name), "{lines:#?}");
    }
    assert!(
        problems[9]
            .ends_with("too many presets: at most 9 (the keys 1 to 9 apply them), found 800"),
        "{lines:#?}"
    );
}
