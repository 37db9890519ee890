// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/worker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

namespace aeroframe::io {

Worker::Worker(const Plan& plan, Sink& sink)
    : plan_(plan), sink_(sink), stage_(plan.spec, plan.sources, plan.units, plan.describe_error), unit_(plan.kind == RowKind::sweeps ? "row" : "line") {
  quoted_records_ = plan.kind == RowKind::delimited && plan.input_format == InputFormat::csv;
  if (plan.kind == RowKind::delimited) delimited_.emplace(plan.input_format, plan.column_targets, plan.column_labels);
  if (plan.kind == RowKind::ndjson || plan.kind == RowKind::json_array) json_.emplace(plan.keys);
  row_.value.assign(stage_.inputs(), 0.0);
  row_.present.assign(stage_.inputs(), 0);
  row_.kept.assign(plan.kept, Cell{});
  rec_.assign(stage_.width() + 1, 0.0);
  present_.assign(stage_.width() + 1, 0);
  stage_.init(rec_.data(), present_.data());
  if (plan.spec.batch && plan.kind != RowKind::sweeps) {
    // 64 rows: enough for the batch form's lanes, and few beside a chunk
    // (whose output, diagnostics included, is written when the chunk is
    // done either way): holding them changes nothing a reader sees
    waiting_.resize(64);
    for (Waiting& w : waiting_) {
      w.row = row_;
      w.rec = rec_;
      w.present = present_;
    }
  }
}

// The row the parser fills: row_, or the next waiting one.
RowData& Worker::next_row() { return waiting_.empty() ? row_ : waiting_[waiting_count_].row; }

// A row parsed into next_row(): through the stage now, or once its batch
// is full.  False: stop.
bool Worker::parsed(Chunk& c, std::uint64_t line) {
  if (waiting_.empty()) return handle(c, line);
  Waiting& w = waiting_[waiting_count_++];
  w.line = line;
  return waiting_count_ < waiting_.size() || flush(c);
}

// The waiting rows through the batch kernel, then to the sink in order.
bool Worker::flush(Chunk& c) {
  const std::size_t n = waiting_count_;
  waiting_count_ = 0;
  if (n == 0) return true;
  batch_rows_.clear();
  batch_recs_.clear();
  batch_presents_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    batch_rows_.push_back(&waiting_[k].row);
    batch_recs_.push_back(waiting_[k].rec.data());
    batch_presents_.push_back(waiting_[k].present.data());
  }
  stage_.apply_batch(batch_rows_, batch_recs_, batch_presents_);
  for (std::size_t k = 0; k < n; ++k) {
    Waiting& w = waiting_[k];
    if (!emit(c, w.row, w.rec.data(), w.present.data(), w.line)) return false;  // the rows after it unsaid
  }
  return true;
}

// One parsed row (in row_) through the stage and the sink.  False: stop.
bool Worker::handle(Chunk& c, std::uint64_t line) {
  stage_.apply(row_, rec_.data(), present_.data());
  return emit(c, row_, rec_.data(), present_.data(), line);
}

// A computed row to the sink, or its diagnostic.  False: stop.
bool Worker::emit(Chunk& c, RowData& row, double* rec, char* present, std::uint64_t line) {
  line += plan_.line_offset;
  // "line N: ", made only for a diagnostic (not on every good row)
  auto diag = [&](std::string_view msg) { c.err.put(message_line(plan_, line, msg)); };
  Record r{rec, present, row.kept.data(), row.text, line, unit_, row.error};
  if (row.error.empty()) {
    for (const auto& n : stage_.notes())
      if (std::find_if(c.notes.begin(), c.notes.end(), [&](auto& x) { return x.second == n; }) == c.notes.end())
        c.notes.emplace_back(line, n);
    for (const auto& [k, warning] : stage_.warnings())
      if (rec[stage_.inputs() + k] != 0) diag("warning: " + warning);
    sink_.record(c.out, r);
    c.records = true;
    return true;
  }
  c.failed = true;
  diag(row.error);
  if (plan_.on_error == OnError::abort) {
    c.stop = true;
    return false;
  }
  if (plan_.on_error == OnError::record) {
    sink_.record(c.out, r);
    c.records = true;
  }
  return true;
}

std::string message_line(const Plan& plan, std::uint64_t line, std::string_view message) {
  if (plan.one_liner) return fmt::format("aeroframe: {}\n", message);
  return fmt::format("aeroframe: {} {}: {}\n", plan.kind == RowKind::sweeps ? "row" : "line", line, message);
}

bool Worker::process(Chunk& c) {
  // A chunk's records take about as many bytes as its text (numbers in,
  // numbers out): room for twice as many, set aside at once and touched
  // only as it is written, so that the buffer does not move as it fills.
  c.out.reserve(2 * c.size);
  switch (plan_.kind) {
    case RowKind::delimited:
    case RowKind::ndjson: {
      const std::string_view text = c.text();
      std::size_t pos = 0;
      std::string_view line;
      std::uint64_t more = 0;  // a quoted CSV field's line breaks: the record's lines after its first
      for (std::uint64_t n = c.first_line; next_record(text, pos, line, more, quoted_records_); n += 1 + more) {
        c.lines += 1 + more;
        if (skippable(line)) continue;
        RowData& row = next_row();
        row.line = n;
        if (delimited_) {
          delimited_->parse(line, row);
        } else {
          const std::size_t at = static_cast<std::size_t>(line.data() - c.bytes.data());
          json_->parse(line.data(), line.size(), c.bytes.size() - at, row);
        }
        if (!parsed(c, n)) return false;
      }
      if (!flush(c)) return false;
      break;
    }
    case RowKind::json_array:
      for (const Element& e : c.elements) {
        RowData& row = next_row();
        row.line = e.line;
        json_->parse(c.bytes.data() + e.offset, e.length, c.bytes.size() - e.offset, row);
        if (!parsed(c, e.line)) return false;
      }
      if (!flush(c)) return false;
      break;
    case RowKind::sweeps:
      for (std::uint64_t i = c.sweep_begin; i < c.sweep_end; ++i) {
        // the odometer of the sweeps at row i, last fastest
        std::uint64_t rest = i;
        for (std::size_t k = plan_.sweeps.size(); k-- > 0;) {
          const auto& [slot, sweep] = plan_.sweeps[k];
          row_.value[slot] = sweep.at(rest % sweep.count);
          row_.present[slot] = 1;
          rest /= sweep.count;
        }
        row_.error.clear();
        if (!handle(c, i + 1)) return false;
      }
      break;
  }
  if (!c.fatal.empty()) {  // the input cannot go on: said after the rows before it
    c.failed = true;
    c.err.put("aeroframe: " + c.fatal + "\n");
  }
  return true;
}

}  // namespace aeroframe::io
