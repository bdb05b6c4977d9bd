//! Shards in folders of their own, and gathering them: a shard that finished writes
//! `shards/SSSS-of-NNNN.json` into its folder; [`gather`] checks a set of such folders (same
//! spec and simulator, one shard count, every shard once, every sample once), copies their
//! records into one folder and merges it. No shared file system is needed: each machine
//! generates into a local folder, and the folders are brought together by any means.

use super::merge::merge;
use super::record::{read_record, sample_paths};
use super::spec::{read_meta, Meta};
use super::{io_err, SplitName};
use crate::{Result, SimError};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The mark of a finished shard, `shards/SSSS-of-NNNN.json`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardMark {
    /// The shard's index.
    pub shard: usize,
    /// The number of shards.
    pub shards: usize,
    /// Samples the shard holds.
    pub samples: usize,
}

/// The path of a shard's mark in `dir`.
fn mark_path(dir: &Path, shard: usize, shards: usize) -> PathBuf {
    dir.join("shards")
        .join(format!("{shard:04}-of-{shards:04}.json"))
}

/// Marks shard `shard` of `shards` finished in `dir`, holding `samples` samples.
pub(crate) fn mark_finished(dir: &Path, shard: usize, shards: usize, samples: usize) -> Result<()> {
    let m = ShardMark {
        shard,
        shards,
        samples,
    };
    let p = mark_path(dir, shard, shards);
    let js = serde_json::to_string(&m).map_err(|e| io_err(&p, e))?;
    coerce_mesh::obj::write_atomic(&p, js.as_bytes()).map_err(|e| SimError::Input(e.to_string()))
}

/// The finished shards marked in `dir`.
pub fn finished_shards(dir: &Path) -> Result<Vec<ShardMark>> {
    let d = dir.join("shards");
    if !d.is_dir() {
        return Ok(Vec::new());
    }
    let mut out = Vec::new();
    for e in std::fs::read_dir(&d).map_err(|e| io_err(&d, e))? {
        let p = e.map_err(|e| io_err(&d, e))?.path();
        if p.extension().and_then(|x| x.to_str()) != Some("json") {
            continue;
        }
        let s = std::fs::read_to_string(&p).map_err(|e| io_err(&p, e))?;
        let m: ShardMark = serde_json::from_str(&s).map_err(|e| io_err(&p, e))?;
        if m.shards == 0 || m.shard >= m.shards || p != mark_path(dir, m.shard, m.shards) {
            return Err(io_err(&p, "not a shard mark of coerce data generate"));
        }
        out.push(m);
    }
    out.sort_by_key(|m| m.shard);
    Ok(out)
}

/// What [`gather`] did.
#[derive(Clone, Debug, Default, Serialize)]
pub struct GatherReport {
    /// The number of shards.
    pub shards: usize,
    /// Shard folders read.
    pub folders: usize,
    /// Records copied into the output folder.
    pub copied: usize,
    /// Samples in the merged data set.
    pub samples: usize,
}

/// Copies `from` to `to` atomically.
fn copy(from: &Path, to: &Path) -> Result<()> {
    let b = std::fs::read(from).map_err(|e| io_err(from, e))?;
    coerce_mesh::obj::write_atomic(to, &b).map_err(|e| SimError::Input(e.to_string()))
}

/// Gathers the shard folders `folders` into the data set `out` (new, or one of them) and
/// merges it. Refused, with what is wrong, unless every folder has the same `meta.json`
/// (spec, counts, seed, simulator fingerprint), finished shards of one shard count, every
/// shard in exactly one folder, and every sample's record (checked: hash, size, values) in
/// exactly one folder, its shard's. The merged arrays are those of an unsharded run.
pub fn gather(out: &Path, folders: &[PathBuf]) -> Result<GatherReport> {
    let dirs = distinct_folders(folders)?;
    let meta = same_meta(&dirs)?;
    let owner = shard_owners(&dirs)?;
    let records = sample_owners(&dirs, &meta, &owner)?;
    std::fs::create_dir_all(out).map_err(|e| io_err(out, e))?;
    let out_c = canonical(out)?;
    let lock = coerce_mesh::files::FolderLock::acquire(&out_c, "gather", "coerce data merge")
        .map_err(|e| SimError::Input(e.to_string()))?;
    let copied = copy_into(&out_c, &dirs, &meta, &owner, &records)?;
    drop(lock);
    merge(&out_c)?;
    Ok(GatherReport {
        shards: owner.len(),
        folders: dirs.len(),
        copied,
        samples: records.len(),
    })
}

/// `p` made absolute, links resolved.
fn canonical(p: &Path) -> Result<PathBuf> {
    std::fs::canonicalize(p).map_err(|e| io_err(p, e))
}

/// The folders, canonical; none given twice, at least one.
fn distinct_folders(folders: &[PathBuf]) -> Result<Vec<PathBuf>> {
    if folders.is_empty() {
        return Err(SimError::Input("no shard folders given".into()));
    }
    let mut dirs: Vec<PathBuf> = Vec::new();
    for f in folders {
        let c = canonical(f)?;
        if dirs.contains(&c) {
            return Err(SimError::Input(format!("{} is given twice", f.display())));
        }
        dirs.push(c);
    }
    Ok(dirs)
}

/// The folders' common `meta.json`; the first difference is named.
fn same_meta(dirs: &[PathBuf]) -> Result<Meta> {
    let metas = dirs
        .iter()
        .map(|d| {
            read_meta(d).map_err(|e| {
                SimError::Input(format!(
                    "{}: not a data-set shard folder ({e})",
                    d.display()
                ))
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let meta = &metas[0];
    for (d, m) in dirs.iter().zip(&metas).skip(1) {
        let what = if m.simulator != meta.simulator {
            Some("another simulator (fingerprint)")
        } else if m.spec != meta.spec {
            Some("another spec (preset, counts, seed or parameters)")
        } else if m != meta {
            Some("another garment or body")
        } else {
            None
        };
        if let Some(w) = what {
            return Err(SimError::Input(format!(
                "{} was generated with {w} than {}: its shards cannot be merged",
                d.display(),
                dirs[0].display()
            )));
        }
    }
    Ok(metas.into_iter().next().expect("at least one folder"))
}

/// For every shard (one shard count across the folders), the index of the one folder that
/// holds it finished.
fn shard_owners(dirs: &[PathBuf]) -> Result<Vec<usize>> {
    let mut owner: Vec<Option<usize>> = Vec::new();
    let mut shards = 0;
    for (k, d) in dirs.iter().enumerate() {
        let marks = finished_shards(d)?;
        if marks.is_empty() {
            return Err(SimError::Input(format!(
                "{} holds no finished shard (run `coerce data generate --shard S --shards N --out {}` to its end)",
                d.display(),
                d.display()
            )));
        }
        for m in marks {
            if shards == 0 {
                shards = m.shards;
                owner = vec![None; shards];
            } else if m.shards != shards {
                return Err(SimError::Input(format!(
                    "{} holds shard {} of {}, another folder shards of {shards}: one shard count, please",
                    d.display(),
                    m.shard,
                    m.shards
                )));
            }
            if let Some(j) = owner[m.shard] {
                return Err(SimError::Input(format!(
                    "shard {} of {shards} is in both {} and {}",
                    m.shard,
                    dirs[j].display(),
                    d.display()
                )));
            }
            owner[m.shard] = Some(k);
        }
    }
    let missing: Vec<usize> = (0..shards).filter(|&s| owner[s].is_none()).collect();
    if !missing.is_empty() {
        return Err(SimError::Input(format!(
            "shards {missing:?} of {shards} are in none of the folders (not generated, or not finished)"
        )));
    }
    Ok(owner.into_iter().flatten().collect())
}

/// Every sample `(split, index, folder)`: its record valid in its shard's folder, and in no
/// other folder.
fn sample_owners(
    dirs: &[PathBuf],
    meta: &Meta,
    owner: &[usize],
) -> Result<Vec<(SplitName, usize, usize)>> {
    let (n, dofs, spec) = (meta.n_vertices, meta.dof_names.len(), &meta.spec);
    let mut records = Vec::new();
    for split in SplitName::ALL {
        for i in 0..spec.count(split) {
            let s = spec.global_index(split, i) % owner.len();
            let k = owner[s];
            if read_record(&dirs[k], split, i, n, dofs)?.is_none() {
                return Err(SimError::Input(format!(
                    "{split} sample {i} (shard {s}) is missing from {}, which marks its shard finished",
                    dirs[k].display()
                )));
            }
            for (j, d) in dirs.iter().enumerate() {
                if j != k && sample_paths(d, split, i).0.exists() {
                    return Err(SimError::Input(format!(
                        "{split} sample {i} belongs to shard {s} in {} but is also in {}",
                        dirs[k].display(),
                        d.display()
                    )));
                }
            }
            records.push((split, i, k));
        }
    }
    Ok(records)
}

/// Copies meta, mesh, records and shard marks into `out` (canonical) from the folders that are
/// not `out` itself; refuses an `out` that holds another data set. Returns the records copied.
fn copy_into(
    out: &Path,
    dirs: &[PathBuf],
    meta: &Meta,
    owner: &[usize],
    records: &[(SplitName, usize, usize)],
) -> Result<usize> {
    if !dirs.iter().any(|d| d == out) {
        if out.join("meta.json").exists() && read_meta(out)? != *meta {
            return Err(SimError::Input(format!(
                "{} holds another data set",
                out.display()
            )));
        }
        let src = &dirs[0];
        copy(&src.join("meta.json"), &out.join("meta.json"))?;
        let mesh = src.join("mesh");
        for e in std::fs::read_dir(&mesh).map_err(|e| io_err(&mesh, e))? {
            let p = e.map_err(|e| io_err(&mesh, e))?.path();
            if p.is_file() {
                let name = p.file_name().expect("a file has a name");
                copy(&p, &out.join("mesh").join(name))?;
            }
        }
    }
    let mut copied = 0;
    for &(split, i, k) in records {
        if dirs[k] == out {
            continue;
        }
        let (np, js) = sample_paths(&dirs[k], split, i);
        let (onp, ojs) = sample_paths(out, split, i);
        copy(&np, &onp)?;
        copy(&js, &ojs)?;
        copied += 1;
    }
    let shards = owner.len();
    for (s, &k) in owner.iter().enumerate() {
        if dirs[k] != out {
            copy(&mark_path(&dirs[k], s, shards), &mark_path(out, s, shards))?;
        }
    }
    Ok(copied)
}
