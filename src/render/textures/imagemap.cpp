#include "render/textures/imagemap.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "render/factory_support.h"

namespace ruleta::render {

namespace {

MIPMap::Footprint flipped_footprint(const TexCoord2D& c) {
  return {c.dsdx, c.dsdy, -c.dtdx, -c.dtdy};
}

template <class Enum>
Enum choice(const TextureContext& ctx, const char* name, const char* fallback,
            const std::vector<std::pair<std::string, Enum>>& options) {
  const std::string v = ctx.params.get_string(name, fallback);
  std::vector<std::string> names;
  for (const auto& [n, e] : options) {
    if (n == v) return e;
    names.push_back(n);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw io::ParseError(ctx.params.find(name)->loc,
                       ctx.what + ": unknown " + name + " '" + io::quote_for_message(v) + "'" +
                           io::did_you_mean(v, names) + "; the choices are " + list);
}

ColorEncoding encoding_param(const TextureContext& ctx) {
  const std::string e = ctx.params.get_string("encoding", "sRGB");
  if (e == "sRGB") return {ColorEncoding::Kind::srgb};
  if (e == "linear") return {ColorEncoding::Kind::linear};
  if (e.rfind("gamma ", 0) == 0) {
    char* end = nullptr;
    const double g = std::strtod(e.c_str() + 6, &end);
    if (end != e.c_str() + 6 && *end == '\0' && g > 0.0 && g < 100.0)
      return {ColorEncoding::Kind::gamma, g};
  }
  throw io::ParseError(ctx.params.find("encoding")->loc,
                       ctx.what + ": unknown encoding '" + io::quote_for_message(e) +
                           "'; the encodings are sRGB, linear and \"gamma g\" (0 < g < 100)");
}

ImageLookup image_lookup(const TextureContext& ctx) {
  const std::string file = ctx.params.get_filename("filename");
  if (file.empty())
    throw io::ParseError(ctx.loc, ctx.what + ": imagemap needs a \"string filename\"");
  ImageLookup l;
  l.filter = choice<MipFilter>(ctx, "filter", "bilinear",
                               {{"point", MipFilter::point},
                                {"bilinear", MipFilter::bilinear},
                                {"trilinear", MipFilter::trilinear},
                                {"ewa", MipFilter::ewa},
                                {"EWA", MipFilter::ewa}});
  l.wrap = choice<WrapMode>(ctx, "wrap", "repeat",
                            {{"repeat", WrapMode::repeat},
                             {"black", WrapMode::black},
                             {"clamp", WrapMode::clamp},
                             {"octahedralsphere", WrapMode::octahedral_sphere}});
  l.max_anisotropy = ctx.params.get_float("maxanisotropy", 8.0);
  if (!(l.max_anisotropy >= 1.0))
    throw io::ParseError(ctx.params.find("maxanisotropy")->loc,
                         ctx.what + ": maxanisotropy must be at least 1");
  l.scale = ctx.params.get_float("scale", 1.0);
  l.invert = ctx.params.get_bool("invert", false);
  l.mapping = TextureMapping2D::from_params(ctx.params, ctx.texture_from_world, ctx.what);
  const ColorEncoding encoding = encoding_param(ctx);
  l.mipmap = located(ctx.loc, ctx.what + ": ", [&] { return ctx.images.mipmap(file, encoding); });
  return l;
}

}  // namespace

Rgb ImageSpectrumTexture::evaluate(const TextureEvalContext& ctx) const {
  const TexCoord2D c = l_.mapping.map(ctx);
  Rgb v = l_.mipmap->filter_rgb({c.st.x, 1.0 - c.st.y}, flipped_footprint(c), l_.filter, l_.wrap,
                                l_.max_anisotropy) *
          l_.scale;
  if (l_.invert) v = {std::max(0.0, 1.0 - v.r), std::max(0.0, 1.0 - v.g), std::max(0.0, 1.0 - v.b)};
  return v;
}

double ImageFloatTexture::evaluate(const TextureEvalContext& ctx) const {
  const TexCoord2D c = l_.mapping.map(ctx);
  const double v = l_.mipmap->filter_scalar({c.st.x, 1.0 - c.st.y}, flipped_footprint(c), l_.filter,
                                            l_.wrap, l_.max_anisotropy) *
                   l_.scale;
  return l_.invert ? std::max(0.0, 1.0 - v) : v;
}

std::unique_ptr<FloatTexture> create_imagemap_float_texture(const TextureContext& ctx) {
  return std::make_unique<ImageFloatTexture>(image_lookup(ctx));
}

std::unique_ptr<SpectrumTexture> create_imagemap_spectrum_texture(const TextureContext& ctx) {
  return std::make_unique<ImageSpectrumTexture>(image_lookup(ctx));
}

}  // namespace ruleta::render
