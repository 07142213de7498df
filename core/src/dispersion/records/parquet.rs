//! Records as Parquet through the column writer (no Arrow), uncompressed, with the run's
//! [`Meta`] in the file's key-value metadata; and the reader a merge uses.

use super::meta::Meta;
use super::{Cell, RecordWriter, cells, column_names, mode_from_label};
use crate::dispersion::outcome::Outcome;
use parquet::basic::{ConvertedType, Repetition, Type as Physical};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::errors::ParquetError;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::record::Field;
use parquet::schema::types::ColumnPath;
use parquet::schema::types::Type;
use std::fs::File;
use std::io;
use std::sync::Arc;

/// Rows per row group.
const ROW_GROUP: usize = 65_536;

fn io_error(e: ParquetError) -> io::Error {
    io::Error::other(e.to_string())
}

/// One column's buffered values.
enum Column {
    Index(Vec<i64>),
    Number(Vec<Option<f64>>),
    Text(Vec<Option<String>>),
    Flag(Vec<Option<bool>>),
}

fn schema(keys: &[String]) -> io::Result<Type> {
    let names = column_names(keys);
    let mut fields = Vec::with_capacity(names.len());
    for (i, name) in names.iter().enumerate() {
        let builder = match name.as_str() {
            "sample" => Type::primitive_type_builder(name, Physical::INT64)
                .with_repetition(Repetition::REQUIRED),
            "mode" | "error" => Type::primitive_type_builder(name, Physical::BYTE_ARRAY)
                .with_converted_type(ConvertedType::UTF8)
                .with_repetition(Repetition::OPTIONAL),
            "tumbled_before_impact" if i > keys.len() => {
                Type::primitive_type_builder(name, Physical::BOOLEAN)
                    .with_repetition(Repetition::OPTIONAL)
            }
            _ => Type::primitive_type_builder(name, Physical::DOUBLE)
                .with_repetition(Repetition::OPTIONAL),
        };
        fields.push(Arc::new(builder.build().map_err(io_error)?));
    }
    Type::group_type_builder("record")
        .with_fields(fields)
        .build()
        .map_err(io_error)
}

pub struct Writer {
    file: SerializedFileWriter<File>,
    columns: Vec<Column>,
    rows: usize,
}

impl Writer {
    pub fn new(file: File, meta: &Meta) -> io::Result<Self> {
        let pairs = meta
            .pairs()
            .into_iter()
            .map(|(k, v)| KeyValue::new(k, v))
            .collect();
        // Drawn values and outcomes are nearly all distinct: a dictionary of them only costs
        // a hash per value. The two text columns repeat a few strings.
        let props = ["mode", "error"]
            .into_iter()
            .fold(
                WriterProperties::builder().set_dictionary_enabled(false),
                |b, name| b.set_column_dictionary_enabled(ColumnPath::from(name), true),
            )
            .set_key_value_metadata(Some(pairs))
            .set_created_by(format!("tumble {}", meta.version))
            .build();
        let schema = Arc::new(schema(&meta.keys)?);
        let columns = schema
            .get_fields()
            .iter()
            .map(|f| match f.get_physical_type() {
                Physical::INT64 => Column::Index(Vec::new()),
                Physical::BYTE_ARRAY => Column::Text(Vec::new()),
                Physical::BOOLEAN => Column::Flag(Vec::new()),
                _ => Column::Number(Vec::new()),
            })
            .collect();
        Ok(Self {
            file: SerializedFileWriter::new(file, schema, Arc::new(props)).map_err(io_error)?,
            columns,
            rows: 0,
        })
    }

    fn flush_group(&mut self) -> io::Result<()> {
        if self.rows == 0 {
            return Ok(());
        }
        let mut group = self.file.next_row_group().map_err(io_error)?;
        for column in &mut self.columns {
            let Some(mut writer) = group.next_column().map_err(io_error)? else {
                break;
            };
            fn levels<T>(v: &[Option<T>]) -> Vec<i16> {
                v.iter().map(|x| i16::from(x.is_some())).collect()
            }
            match column {
                Column::Index(v) => {
                    writer
                        .typed::<Int64Type>()
                        .write_batch(v, None, None)
                        .map_err(io_error)?;
                    v.clear();
                }
                Column::Number(v) => {
                    let values: Vec<f64> = v.iter().flatten().copied().collect();
                    let defs = levels(v);
                    writer
                        .typed::<DoubleType>()
                        .write_batch(&values, Some(&defs), None)
                        .map_err(io_error)?;
                    v.clear();
                }
                Column::Text(v) => {
                    let values: Vec<ByteArray> = v
                        .iter()
                        .flatten()
                        .map(|s| ByteArray::from(s.as_str()))
                        .collect();
                    let defs = levels(v);
                    writer
                        .typed::<ByteArrayType>()
                        .write_batch(&values, Some(&defs), None)
                        .map_err(io_error)?;
                    v.clear();
                }
                Column::Flag(v) => {
                    let values: Vec<bool> = v.iter().flatten().copied().collect();
                    let defs = levels(v);
                    writer
                        .typed::<BoolType>()
                        .write_batch(&values, Some(&defs), None)
                        .map_err(io_error)?;
                    v.clear();
                }
            }
            writer.close().map_err(io_error)?;
        }
        group.close().map_err(io_error)?;
        self.rows = 0;
        Ok(())
    }
}

impl RecordWriter for Writer {
    fn write(&mut self, batch: &[Outcome]) -> io::Result<()> {
        for o in batch {
            for (column, cell) in self.columns.iter_mut().zip(cells(o)) {
                match (column, cell) {
                    (Column::Index(v), Cell::Index(x)) => v.push(x as i64),
                    (Column::Number(v), Cell::Number(x)) => v.push(x),
                    (Column::Text(v), Cell::Text(x)) => v.push(x.map(str::to_string)),
                    (Column::Flag(v), Cell::Flag(x)) => v.push(x),
                    _ => return Err(io::Error::other("a record does not fit its columns")),
                }
            }
            self.rows += 1;
            if self.rows == ROW_GROUP {
                self.flush_group()?;
            }
        }
        Ok(())
    }

    fn finish(mut self: Box<Self>) -> io::Result<()> {
        self.flush_group()?;
        let file = self.file.into_inner().map_err(io_error)?;
        file.sync_all()
    }
}

/// The metadata and the records of a Parquet record file; `Err` says what is wrong with it.
pub fn read(path: &std::path::Path) -> Result<(Meta, Vec<Outcome>), String> {
    let file = File::open(path).map_err(|e| e.to_string())?;
    let reader = SerializedFileReader::new(file)
        .map_err(|e| format!("not a readable Parquet file ({e}); was it cut short?"))?;
    let pairs: Vec<(String, String)> = reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .map(|kv| {
            kv.iter()
                .map(|p| (p.key.clone(), p.value.clone().unwrap_or_default()))
                .collect()
        })
        .unwrap_or_default();
    let meta = Meta::from_pairs(&pairs)?;
    let names = column_names(&meta.keys);
    let mut out = Vec::new();
    for row in reader.get_row_iter(None).map_err(|e| e.to_string())? {
        let row = row.map_err(|e| format!("a row cannot be read ({e})"))?;
        let fields: Vec<(&String, &Field)> = row.get_column_iter().collect();
        if fields.len() != names.len() || fields.iter().zip(&names).any(|(f, n)| f.0 != n) {
            return Err("its columns are not those of its dispersed keys".into());
        }
        out.push(outcome(&fields, meta.keys.len())?);
    }
    Ok((meta, out))
}

fn outcome(fields: &[(&String, &Field)], keys: usize) -> Result<Outcome, String> {
    let wrong = |name: &str| format!("column {name} holds a value of the wrong type");
    let number = |i: usize| match fields[i].1 {
        Field::Null => Ok(None),
        Field::Double(v) => Ok(Some(*v)),
        _ => Err(wrong(fields[i].0)),
    };
    let text = |i: usize| match fields[i].1 {
        Field::Null => Ok(None),
        Field::Str(s) => Ok(Some(s.clone())),
        _ => Err(wrong(fields[i].0)),
    };
    let sample = match fields[0].1 {
        Field::Long(v) if *v >= 0 => *v as u64,
        _ => return Err(wrong("sample")),
    };
    let at = 1 + keys;
    let mode = match text(at)? {
        None => None,
        Some(label) => Some(mode_from_label(&label).ok_or_else(|| wrong("mode"))?),
    };
    let tumbled = match fields[at + 7].1 {
        Field::Null => None,
        Field::Bool(b) => Some(*b),
        _ => return Err(wrong("tumbled_before_impact")),
    };
    Ok(Outcome {
        sample,
        drawn: (1..at).map(number).collect::<Result<_, _>>()?,
        mode,
        transition_time_s: number(at + 1)?,
        impact_time_s: number(at + 2)?,
        impact_x_m: number(at + 3)?,
        impact_speed_m_s: number(at + 4)?,
        impact_flight_path_deg: number(at + 5)?,
        impact_energy_j: number(at + 6)?,
        tumbled_before_impact: tumbled,
        alpha_acc_max_rad_s2: number(at + 8)?,
        error: text(at + 9)?,
        rhs_evals: 0,
    })
}
