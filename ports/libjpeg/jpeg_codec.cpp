#include "jpeg_codec.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <jpeglib.h>

namespace swiftlet::jpeg {

namespace {

// libjpeg reports fatal errors through error_exit, which must not return: jump back to the
// call's setjmp (the only way out of the C library; no C++ objects live across the jump).
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};
void on_error(j_common_ptr info) {
  auto* e = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}
void on_message(j_common_ptr, int) {}  // warnings (e.g. corrupt data) are not printed

void set_error(std::string* error, const char* message) {
  if (error) *error = message;
}

// A decompressor reporting through ErrorManager. The setjmp stays in each caller: the jump
// must land in a frame that is still live.
struct Decompressor {
  jpeg_decompress_struct d{};
  ErrorManager err{};
  Decompressor() {
    d.err = jpeg_std_error(&err.base);
    err.base.error_exit = on_error;
    err.base.emit_message = on_message;
  }
  void open(const std::uint8_t* data, std::size_t size) {
    jpeg_create_decompress(&d);
    jpeg_mem_src(&d, data, static_cast<unsigned long>(size));
    jpeg_read_header(&d, TRUE);
  }
};

}  // namespace

std::vector<std::uint8_t> encode(const Image& image, const EncodeOptions& options) {
  jpeg_compress_struct c{};
  ErrorManager err{};
  c.err = jpeg_std_error(&err.base);
  err.base.error_exit = on_error;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  std::vector<std::uint8_t> out;
  if (setjmp(err.jump)) {
    jpeg_destroy_compress(&c);
    std::free(buffer);
    return {};
  }
  jpeg_create_compress(&c);
  jpeg_mem_dest(&c, &buffer, &size);
  c.image_width = static_cast<JDIMENSION>(image.width);
  c.image_height = static_cast<JDIMENSION>(image.height);
  c.input_components = 3;
  c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, options.quality, TRUE);
  c.optimize_coding = options.optimize_huffman ? TRUE : FALSE;  // default: Annex K tables
  c.restart_interval = options.restart_interval;
  if (options.grayscale) {
    jpeg_set_colorspace(&c, JCS_GRAYSCALE);
  } else {
    c.comp_info[0].h_samp_factor = 2;
    c.comp_info[0].v_samp_factor = options.subsample_422 ? 1 : 2;
    for (int i = 1; i < 3; ++i) c.comp_info[i].h_samp_factor = c.comp_info[i].v_samp_factor = 1;
  }
  if (options.progressive) jpeg_simple_progression(&c);
  jpeg_start_compress(&c, TRUE);
  const auto stride = static_cast<std::size_t>(image.width) * 3;
  while (c.next_scanline < c.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image.rgb.data() + c.next_scanline * stride);
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  out.assign(buffer, buffer + size);
  jpeg_destroy_compress(&c);
  std::free(buffer);
  return out;
}

bool decode(const std::uint8_t* data, std::size_t size, Image& out, std::string* error) {
  Decompressor x;
  jpeg_decompress_struct& d = x.d;
  if (setjmp(x.err.jump)) {
    set_error(error, x.err.message);
    jpeg_destroy_decompress(&d);
    return false;
  }
  x.open(data, size);
  d.out_color_space = JCS_RGB;
  d.dct_method = JDCT_ISLOW;
  jpeg_start_decompress(&d);
  out.width = static_cast<int>(d.output_width);
  out.height = static_cast<int>(d.output_height);
  const auto stride = static_cast<std::size_t>(out.width) * 3;
  out.rgb.resize(stride * d.output_height);
  while (d.output_scanline < d.output_height) {
    JSAMPROW row = out.rgb.data() + d.output_scanline * stride;
    jpeg_read_scanlines(&d, &row, 1);
  }
  jpeg_finish_decompress(&d);
  jpeg_destroy_decompress(&d);
  return true;
}

void allocate_planes(const video::JpegHeader& header, CoefficientPlanes& planes) {
  planes.components = header.component_count;
  for (int c = 0; c < header.component_count; ++c) {
    planes.blocks_w[c] = header.mcus_x * header.components[c].h;
    planes.blocks_h[c] = header.mcus_y * header.components[c].v;
    planes.plane[c].assign(planes.blocks(c) * 64, 0);
  }
}

bool read_coefficients(const std::uint8_t* data, std::size_t size, CoefficientPlanes& out,
                       std::string* error) {
  Decompressor x;
  jpeg_decompress_struct& d = x.d;
  if (setjmp(x.err.jump)) {
    set_error(error, x.err.message);
    jpeg_destroy_decompress(&d);
    return false;
  }
  x.open(data, size);
  jvirt_barray_ptr* arrays = jpeg_read_coefficients(&d);
  out.components = d.num_components;
  for (int c = 0; c < d.num_components && c < video::kMaxComponents; ++c) {
    const jpeg_component_info& info = d.comp_info[c];
    // Whole MCUs, like the scan (libjpeg's arrays are padded to the sampling factors); a
    // single-component scan has one block per MCU.
    if (d.comps_in_scan == 1) {
      out.blocks_w[c] = static_cast<int>(info.width_in_blocks);
      out.blocks_h[c] = static_cast<int>(info.height_in_blocks);
    } else {
      out.blocks_w[c] = static_cast<int>(d.MCUs_per_row) * info.h_samp_factor;
      out.blocks_h[c] = static_cast<int>(d.total_iMCU_rows) * info.v_samp_factor;
    }
    out.plane[c].assign(out.blocks(c) * 64, 0);
    for (int by = 0; by < out.blocks_h[c]; ++by) {
      JBLOCKARRAY rows = (*d.mem->access_virt_barray)(reinterpret_cast<j_common_ptr>(&d), arrays[c],
                                                      static_cast<JDIMENSION>(by), 1, FALSE);
      for (int bx = 0; bx < out.blocks_w[c]; ++bx) {
        std::memcpy(out.block(c, bx, by), rows[0][bx], 64 * sizeof(std::int16_t));
      }
    }
  }
  jpeg_finish_decompress(&d);
  jpeg_destroy_decompress(&d);
  return true;
}

bool render(const video::JpegHeader& header, const CoefficientPlanes& planes, Image& out,
            std::string* error) {
  // Write the coefficients as a baseline JPEG (libjpeg's transcoding path), then decode it.
  jpeg_compress_struct c{};
  ErrorManager err{};
  c.err = jpeg_std_error(&err.base);
  err.base.error_exit = on_error;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  if (setjmp(err.jump)) {
    set_error(error, err.message);
    jpeg_destroy_compress(&c);
    std::free(buffer);
    return false;
  }
  jpeg_create_compress(&c);
  jpeg_mem_dest(&c, &buffer, &size);
  c.image_width = header.width;
  c.image_height = header.height;
  c.input_components = header.component_count;
  c.in_color_space = header.component_count == 1 ? JCS_GRAYSCALE : JCS_YCbCr;
  jpeg_set_defaults(&c);
  jpeg_set_colorspace(&c, c.in_color_space);
  c.optimize_coding = FALSE;
  for (int t = 0; t < 4; ++t) {
    if (!header.quant_present[t]) continue;
    if (!c.quant_tbl_ptrs[t])
      c.quant_tbl_ptrs[t] = jpeg_alloc_quant_table(reinterpret_cast<j_common_ptr>(&c));
    for (int k = 0; k < 64; ++k)
      c.quant_tbl_ptrs[t]->quantval[k] = header.quant[t][k];  // natural order
    c.quant_tbl_ptrs[t]->sent_table = FALSE;
  }
  jvirt_barray_ptr arrays[video::kMaxComponents] = {};
  for (int i = 0; i < header.component_count; ++i) {
    jpeg_component_info& info = c.comp_info[i];
    info.h_samp_factor = header.components[i].h;
    info.v_samp_factor = header.components[i].v;
    info.quant_tbl_no = header.components[i].quant_table;
    arrays[i] = (*c.mem->request_virt_barray)(reinterpret_cast<j_common_ptr>(&c), JPOOL_IMAGE, TRUE,
                                              static_cast<JDIMENSION>(planes.blocks_w[i]),
                                              static_cast<JDIMENSION>(planes.blocks_h[i]),
                                              static_cast<JDIMENSION>(info.v_samp_factor));
  }
  jpeg_write_coefficients(&c, arrays);  // realises the arrays
  for (int i = 0; i < header.component_count; ++i) {
    for (int by = 0; by < planes.blocks_h[i]; ++by) {
      JBLOCKARRAY rows = (*c.mem->access_virt_barray)(reinterpret_cast<j_common_ptr>(&c), arrays[i],
                                                      static_cast<JDIMENSION>(by), 1, TRUE);
      std::memcpy(rows[0][0], planes.block(i, 0, by),
                  static_cast<std::size_t>(planes.blocks_w[i]) * 64 * sizeof(std::int16_t));
    }
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  const bool ok = decode(buffer, size, out, error);
  std::free(buffer);
  return ok;
}

}  // namespace swiftlet::jpeg
