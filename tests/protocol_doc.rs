//! `docs/EXTERNAL_PROTOCOL.md` and the protocol types agree: every message the harness sends
//! and every message a localizer may send, serialized from the types with every optional field
//! filled, conforms to the JSON schema the document gives for it (keys, required keys,
//! constants, nested objects). Guards the document against drifting from the code.

use std::collections::BTreeMap;

use scenarios::external::protocol::{
    FromLocalizer, InitMsg, MountMsg, PROTOCOL_VERSION, PoseMsg, RunMsg, ScanMsg, ToLocalizer,
};
use serde_json::Value;

/// The schemas of the document, by section ("harness" / "localizer") and message type.
fn schemas() -> BTreeMap<(String, String), Value> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/EXTERNAL_PROTOCOL.md");
    let text = std::fs::read_to_string(path).expect("the protocol document");
    let mut out = BTreeMap::new();
    let (mut section, mut name) = (String::new(), String::new());
    let mut block: Option<String> = None;
    for line in text.lines() {
        if let Some(h) = line.strip_prefix("## Messages from the ") {
            section = h.trim().to_string();
        } else if let Some(h) = line.strip_prefix("### `") {
            name = h.trim_end_matches('`').to_string();
        } else if line == "```json" {
            block = Some(String::new());
        } else if line == "```" && block.is_some() {
            let b = block.take().unwrap();
            let v: Value = serde_json::from_str(&b)
                .unwrap_or_else(|e| panic!("schema of {section}/{name} is not JSON: {e}"));
            out.insert((section.clone(), name.clone()), v);
        } else if let Some(b) = block.as_mut() {
            b.push_str(line);
            b.push('\n');
        }
    }
    out
}

fn conforms(v: &Value, schema: &Value, root: &Value, at: &str) -> Result<(), String> {
    let schema = match schema.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let key = r.trim_start_matches("#/$defs/");
            &root["$defs"][key]
        }
        None => schema,
    };
    if let Some(c) = schema.get("const")
        && v != c
    {
        return Err(format!("{at}: {v} is not the constant {c}"));
    }
    let Some(props) = schema.get("properties").and_then(Value::as_object) else {
        return Ok(());
    };
    let obj = v.as_object().ok_or(format!("{at}: not an object"))?;
    for req in schema["required"].as_array().into_iter().flatten() {
        let k = req.as_str().unwrap();
        if !obj.contains_key(k) {
            return Err(format!("{at}: required `{k}` missing"));
        }
    }
    for (k, val) in obj {
        match props.get(k) {
            Some(p) => conforms(val, p, root, &format!("{at}.{k}"))?,
            None if schema["additionalProperties"] == Value::Bool(false) => {
                return Err(format!("{at}: `{k}` is not in the schema"));
            }
            None => {}
        }
    }
    Ok(())
}

fn pose() -> PoseMsg {
    PoseMsg {
        x: 1.0,
        y: 2.0,
        yaw: 0.5,
    }
}

#[test]
fn every_message_conforms_to_its_documented_schema() {
    let s = schemas();
    let harness = [
        ToLocalizer::Hello {
            protocol_version: PROTOCOL_VERSION,
            run: RunMsg {
                scenario: "s".into(),
                trial: 0,
                localizer: "l".into(),
            },
            seed: 7,
        },
        ToLocalizer::Map {
            yaml: "/tmp/map.yaml".into(),
            image: "/tmp/map.pgm".into(),
            resolution: 0.05,
            origin: [0.0, 0.0, 0.0],
            width: 10,
            height: 10,
            laser_mount: MountMsg {
                x: 0.1,
                y: 0.0,
                yaw: 0.0,
                inverted: true,
            },
        },
        ToLocalizer::Init(InitMsg::Global),
        ToLocalizer::Init(InitMsg::Tracking {
            mean: pose(),
            covariance: [0.0; 9],
        }),
        ToLocalizer::Init(InitMsg::Particles {
            poses: vec![[1.0, 2.0, 3.0]],
        }),
        ToLocalizer::Tick {
            seq: 0,
            stamp: 0.0,
            odom: pose(),
            scan: ScanMsg {
                angle_min: -3.1,
                angle_increment: 0.1,
                range_min: 0.1,
                range_max: 12.0,
                ranges: vec![Some(1.0), None],
            },
            want_particles: true,
        },
        ToLocalizer::Bye,
    ];
    let localizer = [
        FromLocalizer::Hello {
            protocol_version: 1,
            name: "n".into(),
            version: "v".into(),
        },
        FromLocalizer::Ready,
        FromLocalizer::Estimate {
            seq: 1,
            pose: pose(),
            covariance: Some([0.0; 9]),
            mass: Some(0.5),
            lost: Some(false),
            corrected: Some(true),
            particle_count: Some(3),
            particles: Some(vec![[1.0, 2.0, 0.5, 1.0]]),
        },
        FromLocalizer::None { seq: 1 },
        FromLocalizer::Error {
            message: "m".into(),
        },
    ];
    let mut seen = 0;
    for (section, msgs) in [
        (
            "harness",
            harness
                .iter()
                .map(|m| serde_json::to_value(m).unwrap())
                .collect::<Vec<_>>(),
        ),
        (
            "localizer",
            localizer
                .iter()
                .map(|m| serde_json::to_value(m).unwrap())
                .collect(),
        ),
    ] {
        for v in msgs {
            let t = v["type"].as_str().unwrap().to_string();
            let schema = s
                .get(&(section.to_string(), t.clone()))
                .unwrap_or_else(|| panic!("no schema for {section} message `{t}`"));
            conforms(&v, schema, schema, &format!("{section}/{t}")).unwrap();
            seen += 1;
        }
    }
    assert_eq!(seen, 12);
    // One schema per message type, and nothing documented that the code does not send.
    assert_eq!(s.len(), 10, "{:?}", s.keys().collect::<Vec<_>>());
    // The documented version is the harness's.
    let hello = &s[&("harness".to_string(), "hello".to_string())];
    assert_eq!(
        hello["properties"]["protocol_version"]["const"],
        PROTOCOL_VERSION
    );
}
