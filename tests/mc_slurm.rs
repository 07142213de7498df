//! Four array tasks of a dispersion run on a one-node Slurm cluster that this test starts in
//! a scratch folder and stops again, then a merge job that depends on them: the same summary
//! as one process.

mod mc_support;

use mc_support::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// How long the node may take to come up, and the jobs to finish.
const NODE_WAIT: Duration = Duration::from_secs(60);

/// munged, slurmctld and slurmd of one scratch folder; stopped by their pid files on drop.
struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
}

fn text(o: &std::process::Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn output_of(program: &str, args: &[&str]) -> Result<String, String> {
    let o = Command::new(program)
        .args(args)
        .output()
        .map_err(|e| format!("{program}: {e}"))?;
    check(o.status.success(), || {
        format!("{program} {args:?}: {}", text(&o))
    })?;
    Ok(String::from_utf8_lossy(&o.stdout).into_owned())
}

impl Cluster {
    fn start(dir: &Path) -> Result<Self, String> {
        let host = output_of("hostname", &["-s"])?.trim().to_string();
        let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
        let p = |name: &str| dir.join(name).display().to_string();
        for sub in ["state", "spool"] {
            std::fs::create_dir_all(dir.join(sub)).map_err(|e| e.to_string())?;
        }
        // munge: a private key and socket, so that nothing outside the folder is touched.
        let key: Vec<u8> = (0..1024u32)
            .map(|i| {
                (i.wrapping_mul(2_654_435_761)
                    .wrapping_add(std::process::id())
                    >> 13) as u8
            })
            .collect();
        std::fs::write(dir.join("munge.key"), key).map_err(|e| e.to_string())?;
        output_of("chmod", &["400", &p("munge.key")])?;
        output_of(
            "munged",
            &[
                "--force",
                &format!("--key-file={}", p("munge.key")),
                &format!("--socket={}", p("munge.socket")),
                &format!("--pid-file={}", p("munged.pid")),
                &format!("--log-file={}", p("munged.log")),
                &format!("--seed-file={}", p("munged.seed")),
            ],
        )?;
        // A port pair of our own, so that two test runs on one machine do not meet.
        let port = 20_000 + (std::process::id() % 20_000) * 2;
        let conf = format!(
            "ClusterName=tumbletest\n\
             SlurmctldHost={host}\n\
             SlurmUser=root\n\
             SlurmdUser=root\n\
             SlurmctldPort={port}\n\
             SlurmdPort={}\n\
             AuthType=auth/munge\n\
             AuthInfo=socket={}\n\
             CredType=cred/munge\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             ReturnToService=2\n\
             MpiDefault=none\n\
             SchedulerType=sched/backfill\n\
             JobCompType=jobcomp/none\n\
             AccountingStorageType=accounting_storage/none\n\
             StateSaveLocation={}\n\
             SlurmdSpoolDir={}\n\
             SlurmctldPidFile={}\n\
             SlurmdPidFile={}\n\
             SlurmctldLogFile={}\n\
             SlurmdLogFile={}\n\
             NodeName={host} CPUs={cpus} State=UNKNOWN\n\
             PartitionName=test Nodes={host} Default=YES MaxTime=INFINITE State=UP\n",
            port + 1,
            p("munge.socket"),
            p("state"),
            p("spool"),
            p("slurmctld.pid"),
            p("slurmd.pid"),
            p("slurmctld.log"),
            p("slurmd.log"),
        );
        let conf_path = dir.join("slurm.conf");
        std::fs::write(&conf_path, conf).map_err(|e| e.to_string())?;
        let cluster = Cluster {
            dir: dir.to_path_buf(),
            conf: conf_path,
        };
        cluster.daemon("slurmctld")?;
        cluster.daemon("slurmd")?;
        cluster.wait_for_node()?;
        Ok(cluster)
    }

    fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    fn run(&self, program: &str, args: &[&str]) -> Result<String, String> {
        let o = self
            .command(program)
            .args(args)
            .output()
            .map_err(|e| format!("{program}: {e}"))?;
        check(o.status.success(), || {
            format!("{program} {args:?}: {}", text(&o))
        })?;
        Ok(String::from_utf8_lossy(&o.stdout).into_owned())
    }

    fn daemon(&self, program: &str) -> Result<(), String> {
        self.run(program, &[]).map(|_| ())
    }

    fn wait_for_node(&self) -> Result<(), String> {
        let start = Instant::now();
        loop {
            let state = self.run("sinfo", &["-h", "-o", "%t"]).unwrap_or_default();
            if state.trim() == "idle" {
                return Ok(());
            }
            if start.elapsed() > NODE_WAIT {
                let log =
                    std::fs::read_to_string(self.dir.join("slurmctld.log")).unwrap_or_default();
                let tail: Vec<&str> = log.lines().rev().take(5).collect();
                return Err(format!(
                    "the node never became idle (state {state:?}); {tail:?}"
                ));
            }
            std::thread::sleep(Duration::from_millis(250));
        }
    }
}

impl Drop for Cluster {
    /// Stops each daemon by its pid file and waits (boundedly) until it has gone, so that
    /// the scratch folder can then be removed.
    fn drop(&mut self) {
        for pid_file in ["slurmd.pid", "slurmctld.pid", "munged.pid"] {
            let Ok(pid) = std::fs::read_to_string(self.dir.join(pid_file)) else {
                continue;
            };
            let pid = pid.trim().to_string();
            let _ = Command::new("kill").arg(&pid).status();
            let start = Instant::now();
            while start.elapsed() < Duration::from_secs(10)
                && Command::new("kill")
                    .args(["-0", &pid])
                    .stderr(std::process::Stdio::null())
                    .status()
                    .is_ok_and(|s| s.success())
            {
                std::thread::sleep(Duration::from_millis(100));
            }
        }
    }
}

fn four_array_tasks_on_slurm() -> Result<(), String> {
    let dir = scratch("slurm");
    let cluster = Cluster::start(&dir)?;
    let block = dir
        .join("block-${SLURM_ARRAY_TASK_ID}.parquet")
        .display()
        .to_string();
    let quoted: Vec<String> =
        block_args("${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}", &block)
            .iter()
            .map(|a| format!("\"{a}\""))
            .collect();
    let tasks = format!("#!/bin/sh\nexec \"{BIN}\" {}\n", quoted.join(" "));
    std::fs::write(dir.join("tasks.sh"), tasks).map_err(|e| e.to_string())?;
    let files: Vec<String> = (0..4)
        .map(|k| format!("\"{}\"", dir.join(format!("block-{k}.parquet")).display()))
        .collect();
    let merged = dir.join("merged.json");
    let merge_script = format!(
        "#!/bin/sh\nexec \"{BIN}\" mc merge --format json {} > \"{}\"\n",
        files.join(" "),
        merged.display()
    );
    std::fs::write(dir.join("merge.sh"), merge_script).map_err(|e| e.to_string())?;
    let log = |name: &str| format!("--output={}", dir.join(name).display());
    let array = cluster.run(
        "sbatch",
        &[
            "--parsable",
            "--array=0-3",
            "--ntasks=1",
            &log("task-%a.log"),
            &dir.join("tasks.sh").display().to_string(),
        ],
    )?;
    let array = array
        .trim()
        .split(';')
        .next()
        .unwrap_or_default()
        .to_string();
    cluster.run(
        "sbatch",
        &[
            "--parsable",
            "--wait",
            &format!("--dependency=afterok:{array}"),
            &log("merge.log"),
            &dir.join("merge.sh").display().to_string(),
        ],
    )?;
    let text = std::fs::read_to_string(&merged).map_err(|e| {
        let task_log = std::fs::read_to_string(dir.join("task-0.log")).unwrap_or_default();
        format!("no merged summary ({e}); task 0 said: {task_log}")
    })?;
    let v = without_stats(serde_json::from_str(&text).map_err(|e| e.to_string())?);
    check(v == single_run_summary(), || {
        "the merged summary differs from the single run's".into()
    })?;
    drop(cluster);
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}

fn main() {
    let args = libtest_mimic::Arguments::from_args();
    let missing: Vec<&'static str> = ["munged", "slurmctld", "slurmd", "sbatch", "sinfo"]
        .into_iter()
        .filter(|p| !has(p))
        .collect();
    let trials = vec![trial(
        "four_array_tasks_on_slurm",
        missing,
        four_array_tasks_on_slurm,
    )];
    libtest_mimic::run(&args, trials).exit();
}
