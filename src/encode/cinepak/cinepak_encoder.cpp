#include "encode/cinepak/cinepak_encoder.hpp"

#include "core/error.hpp"
#include "encode/cinepak/cinepak_colour.hpp"
#include "encode/cinepak/codebook.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

namespace cgem::encode::cinepak {

namespace {

constexpr int kCodebookSize = 256;
// Chunk ids (Ferguson's names): codebooks of 6-byte YUV entries, replacing
// the first N entries; vectors with a V1/V4 bit per block (keyframes), a
// coded bit then a V1/V4 bit per block (other frames), or all V1.
constexpr std::uint8_t kV4Codebook = 0x20, kV1Codebook = 0x22;
constexpr std::uint8_t kVectorsIntra = 0x30, kVectorsInter = 0x31, kVectorsV1Only = 0x32;
constexpr std::uint8_t kStripIntra = 0x10, kStripInter = 0x11;
// Bits a block costs in each mode: the flag bits of its vector chunk plus indices.
constexpr int kBitsKeyV1 = 1 + 8, kBitsKeyV4 = 1 + 32;
constexpr int kBitsSkip = 1, kBitsInterV1 = 2 + 8, kBitsInterV4 = 2 + 32;

void put16(std::vector<std::uint8_t>& out, std::size_t at, unsigned v) {
    out[at] = static_cast<std::uint8_t>(v >> 8);
    out[at + 1] = static_cast<std::uint8_t>(v);
}
void put24(std::vector<std::uint8_t>& out, std::size_t at, std::size_t v) {
    out[at] = static_cast<std::uint8_t>(v >> 16);
    out[at + 1] = static_cast<std::uint8_t>(v >> 8);
    out[at + 2] = static_cast<std::uint8_t>(v);
}

// Flag bits as the decoder reads them: MSB first from 32-bit big-endian words,
// each word placed where its first bit is needed (before the indices of the
// block that needs it).
class FlagWriter {
public:
    explicit FlagWriter(std::vector<std::uint8_t>& out) : out_(out) {}
    void put(bool bit) {
        if (left_ == 0) {
            word_ = out_.size();
            out_.insert(out_.end(), 4, 0);
            left_ = 32;
        }
        --left_;
        if (bit) out_[word_ + static_cast<std::size_t>(3 - left_ / 8)] |= static_cast<std::uint8_t>(1u << (left_ % 8));
    }

private:
    std::vector<std::uint8_t>& out_;
    std::size_t word_ = 0;
    int left_ = 0;
};

// A chunk: id, 24-bit size including its 4-byte header, then the body.
class ChunkWriter {
public:
    ChunkWriter(std::vector<std::uint8_t>& out, std::uint8_t id) : out_(out), start_(out.size()) {
        out_.insert(out_.end(), {id, 0, 0, 0});
    }
    ~ChunkWriter() { put24(out_, start_ + 1, out_.size() - start_); }
    ChunkWriter(const ChunkWriter&) = delete;
    ChunkWriter& operator=(const ChunkWriter&) = delete;

private:
    std::vector<std::uint8_t>& out_;
    std::size_t start_;
};

void writeCodebook(std::vector<std::uint8_t>& out, std::uint8_t id, const std::vector<Entry>& entries) {
    ChunkWriter chunk(out, id);
    for (const Entry& e : entries) {
        out.insert(out.end(), e.y.begin(), e.y.end());
        out.push_back(static_cast<std::uint8_t>(e.u));
        out.push_back(static_cast<std::uint8_t>(e.v));
    }
}

// A codebook as trained: the entries, what they decode to, and the search
// over the decoded entries' points (what the decoder will really show).
struct TrainedCodebook {
    std::vector<Entry> entries;
    std::vector<DecodedEntry> decoded;
    CodebookSearch search{std::vector<Point>{}};
};

TrainedCodebook train(std::vector<TrainingPoint>& points, int iterations) {
    TrainedCodebook book;
    std::vector<Point> searchPoints;
    for (const Point& c : trainCodebook(points, kCodebookSize, iterations)) {
        const Entry e = quantize(c);
        book.entries.push_back(e);
        book.decoded.push_back(decode(e));
        searchPoints.push_back(pointOf(book.decoded.back()));
    }
    book.search = CodebookSearch(searchPoints);
    return book;
}

int roundDiv4(int v) { return v >= 0 ? (v + 2) / 4 : -((-v + 2) / 4); }

// A 4x4 block: where its 16 pixels are and its points.
struct Block {
    std::array<const std::uint8_t*, 16> px{};  // RGBA, row-major within the block
    std::array<Point, 4> quadrant{};  // V4: top-left, top-right, bottom-left, bottom-right
    Point whole{};  // V1: quadrant means
    std::int64_t skipError = 0;  // against the picture the decoder has now
    bool candidate = false;  // worth coding at all
    std::uint8_t v1 = 0;
    std::array<std::uint8_t, 4> v4{};
    std::int64_t v1Error = 0, v4Error = 0;
    enum class Mode : std::uint8_t { Skip, V1, V4 } mode = Mode::Skip;
};

// Pixel k of quadrant q sits at index (2*(q>>1) + (k>>1)) * 4 + 2*(q&1) + (k&1) of the block.
constexpr std::size_t pixelOf(int q, int k) {
    const auto uq = static_cast<std::size_t>(q), uk = static_cast<std::size_t>(k);
    return (2 * (uq >> 1) + (uk >> 1)) * 4 + 2 * (uq & 1) + (uk & 1);
}

std::int64_t squaredError(const std::uint8_t* rgba, const std::uint8_t* rgb) {
    std::int64_t e = 0;
    for (int c = 0; c < 3; ++c) {
        const int d = int{rgba[c]} - int{rgb[c]};
        e += d * d;
    }
    return e;
}

std::int64_t v1Error(const Block& b, const DecodedEntry& d) {
    std::int64_t e = 0;
    for (int q = 0; q < 4; ++q)
        for (int k = 0; k < 4; ++k) e += squaredError(b.px[pixelOf(q, k)], d[static_cast<std::size_t>(q)].data());
    return e;
}

std::int64_t v4Error(const Block& b, int q, const DecodedEntry& d) {
    std::int64_t e = 0;
    for (int k = 0; k < 4; ++k) e += squaredError(b.px[pixelOf(q, k)], d[static_cast<std::size_t>(k)].data());
    return e;
}

// Keeps only the entries in use, renumbered in their order; `index` maps old
// numbers to new.
std::vector<Entry> compact(const TrainedCodebook& book, const std::array<bool, 256>& used,
                           std::array<std::uint8_t, 256>& index) {
    std::vector<Entry> kept;
    for (std::size_t j = 0; j < book.entries.size(); ++j) {
        if (!used[j]) continue;
        index[j] = static_cast<std::uint8_t>(kept.size());
        kept.push_back(book.entries[j]);
    }
    return kept;
}

// One strip of one frame: the picture in, the decoder's picture (RGB24) it
// updates, and the rate-distortion trade.
struct StripJob {
    const std::uint8_t* image;  // RGBA, the whole frame
    std::uint8_t* recon;  // RGB24, the whole frame
    int width;
    int top, rows;
    bool keyframe;
    std::int64_t lambda;

    int blocksX() const { return width / 4; }
    int blocksY() const { return rows / 4; }
    std::uint8_t* reconAt(int x, int y) const {
        return recon +
               (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    }
    const std::uint8_t* imageAt(int x, int y) const {
        return image +
               (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
    }
    // The extra bits a V4 block costs over a V1 block.
    int extraV4Bits() const { return keyframe ? kBitsKeyV4 - kBitsKeyV1 : kBitsInterV4 - kBitsInterV1; }
};

// Block (bx, by) of the strip: its pixels, points, and whether it is worth coding.
Block readBlock(const StripJob& job, int bx, int by) {
    Block b;
    const int x0 = 4 * bx, y0 = job.top + 4 * by;
    for (int i = 0; i < 16; ++i) b.px[static_cast<std::size_t>(i)] = job.imageAt(x0 + i % 4, y0 + i / 4);
    std::array<int, kDims> sum{};
    for (std::size_t q = 0; q < 4; ++q) {
        const int qi = static_cast<int>(q);
        b.quadrant[q] =
            pointOf({b.px[pixelOf(qi, 0)], b.px[pixelOf(qi, 1)], b.px[pixelOf(qi, 2)], b.px[pixelOf(qi, 3)]});
        for (std::size_t d = 0; d < kDims; ++d) sum[d] += b.quadrant[q][d];
    }
    for (std::size_t d = 0; d < kDims; ++d) b.whole[d] = static_cast<std::int16_t>(roundDiv4(sum[d]));
    if (job.keyframe) {
        b.candidate = true;
    } else {
        for (int i = 0; i < 16; ++i)
            b.skipError += squaredError(b.px[static_cast<std::size_t>(i)], job.reconAt(x0 + i % 4, y0 + i / 4));
        // Not worth coding if even a perfect V1 block would not pay for its bits.
        b.candidate = b.skipError > job.lambda * (kBitsInterV1 - kBitsSkip);
    }
    return b;
}

// The strip's blocks, row by row.
std::vector<Block> readBlocks(const StripJob& job) {
    std::vector<Block> blocks;
    blocks.reserve(static_cast<std::size_t>(job.blocksX()) * static_cast<std::size_t>(job.blocksY()));
    for (int by = 0; by < job.blocksY(); ++by)
        for (int bx = 0; bx < job.blocksX(); ++bx) blocks.push_back(readBlock(job, bx, by));
    return blocks;
}

// The V1 codebook, trained on the blocks worth coding, and each such block's
// nearest entry and its error.
TrainedCodebook matchV1(std::vector<Block>& blocks, int iterations) {
    std::vector<TrainingPoint> points;
    for (const Block& b : blocks)
        if (b.candidate) points.push_back({b.whole, 1});
    TrainedCodebook book;
    if (points.empty()) return book;
    book = train(points, iterations);
    for (Block& b : blocks) {
        if (!b.candidate) continue;
        b.v1 = static_cast<std::uint8_t>(book.search.nearest(b.whole));
        b.v1Error = v1Error(b, book.decoded[b.v1]);
    }
    return book;
}

// V4 can only win where V1 leaves more error than its extra bits cost.
bool mayTakeV4(const Block& b, const StripJob& job) {
    return b.candidate && b.v1Error > job.lambda * job.extraV4Bits();
}

// The V4 codebook, trained on the quadrants of the blocks where V4 may win.
TrainedCodebook trainV4(const std::vector<Block>& blocks, const StripJob& job, int iterations) {
    std::vector<TrainingPoint> points;
    for (const Block& b : blocks)
        if (mayTakeV4(b, job))
            for (const Point& q : b.quadrant) points.push_back({q, 1});
    TrainedCodebook book;
    if (!points.empty()) book = train(points, iterations);
    return book;
}

// The cheapest of skip, V1 and V4 for one block worth coding.
void chooseMode(Block& b, const TrainedCodebook& v4Book, const StripJob& job) {
    std::int64_t bestCost = b.v1Error + job.lambda * (job.keyframe ? kBitsKeyV1 : kBitsInterV1);
    b.mode = Block::Mode::V1;
    if (v4Book.search.size() > 0 && mayTakeV4(b, job)) {
        b.v4Error = 0;
        for (std::size_t q = 0; q < 4; ++q) {
            b.v4[q] = static_cast<std::uint8_t>(v4Book.search.nearest(b.quadrant[q]));
            b.v4Error += v4Error(b, static_cast<int>(q), v4Book.decoded[b.v4[q]]);
        }
        const std::int64_t v4Cost = b.v4Error + job.lambda * (job.keyframe ? kBitsKeyV4 : kBitsInterV4);
        if (v4Cost < bestCost) {
            bestCost = v4Cost;
            b.mode = Block::Mode::V4;
        }
    }
    if (!job.keyframe && b.skipError + job.lambda * kBitsSkip <= bestCost) b.mode = Block::Mode::Skip;
}

// The vector chunk: per block its flag bits, then its (renumbered) indices.
void writeVectors(std::vector<std::uint8_t>& out, std::uint8_t id, const std::vector<Block>& blocks, bool keyframe,
                  const std::array<std::uint8_t, 256>& v1Index, const std::array<std::uint8_t, 256>& v4Index) {
    ChunkWriter chunk(out, id);
    FlagWriter flags(out);
    for (const Block& b : blocks) {
        if (!keyframe) flags.put(b.mode != Block::Mode::Skip);
        if (b.mode == Block::Mode::Skip) continue;
        if (id != kVectorsV1Only) flags.put(b.mode == Block::Mode::V4);
        if (b.mode == Block::Mode::V1)
            out.push_back(v1Index[b.v1]);
        else
            for (std::uint8_t j : b.v4) out.push_back(v4Index[j]);
    }
}

// What the decoder shows once it has the strip: the coded blocks' entries.
void showDecoded(const StripJob& job, const std::vector<Block>& blocks, const TrainedCodebook& v1Book,
                 const TrainedCodebook& v4Book) {
    for (std::size_t n = 0; n < blocks.size(); ++n) {
        const Block& b = blocks[n];
        if (b.mode == Block::Mode::Skip) continue;
        const int bx = static_cast<int>(n % static_cast<std::size_t>(job.blocksX()));
        const int by = static_cast<int>(n / static_cast<std::size_t>(job.blocksX()));
        for (int q = 0; q < 4; ++q) {
            for (int k = 0; k < 4; ++k) {
                const int i = static_cast<int>(pixelOf(q, k));
                const auto qs = static_cast<std::size_t>(q);
                const std::uint8_t* rgb = b.mode == Block::Mode::V1
                                              ? v1Book.decoded[b.v1][qs].data()
                                              : v4Book.decoded[b.v4[qs]][static_cast<std::size_t>(k)].data();
                std::memcpy(job.reconAt(4 * bx + i % 4, job.top + 4 * by + i / 4), rgb, 3);
            }
        }
    }
}

}  // namespace

CinepakEncoder::CinepakEncoder(int width, int height, const EncoderOptions& options)
    : width_(width), height_(height), options_(options) {
    if (width <= 0 || height <= 0 || width % 4 != 0 || height % 4 != 0 || width >= kSideLimit || height >= kSideLimit)
        throw InputError("Cinepak frames must be multiples of 4 wide and high, below " + std::to_string(kSideLimit) +
                         " (got " + std::to_string(width) + "x" + std::to_string(height) + ")");
    if (options.stripRows <= 0 || options.stripRows % 4 != 0)
        throw InputError("Cinepak strip height must be a positive multiple of 4");
    // Vintage decoders read strip and chunk sizes as 16 bits: strips no taller
    // than keeps the worst case (every block V4, both codebooks full) below
    // 64 KiB. Decoders keep at most 32 strips, which wins where both cannot
    // hold (frames wider than about 3800); FFmpeg reads 24-bit sizes.
    const int blocksX = width / 4;
    const int worstBand = blocksX * 4 + (2 * blocksX + 31) / 32 * 4;
    const int worstFixed = 12 + 2 * (4 + kCodebookSize * 6) + 4;
    const int vintageRows = std::max(1, (0xFFFF - worstFixed) / worstBand) * 4;
    const int rows = std::max(std::min(options.stripRows, vintageRows), ((height + 31) / 32 + 3) / 4 * 4);
    for (int top = 0; top < height; top += rows) strips_.push_back({top, std::min(rows, height - top)});
    recon_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0);
}

PacketEncoder::Packet CinepakEncoder::encode(const ImageRGBA8& image) {
    if (image.width() != width_ || image.height() != height_)
        throw InputError("Cinepak encoder: frame is " + std::to_string(image.width()) + "x" +
                         std::to_string(image.height()) + ", not " + std::to_string(width_) + "x" +
                         std::to_string(height_));
    const bool keyframe = frameIndex_ % options_.keyframeInterval == 0;
    out_.clear();
    // Frame header: flags (bit 0: strips keep their own codebooks rather than
    // starting from the previous strip's), 24-bit size, width, height, strips.
    out_.resize(10);
    out_[0] = keyframe ? 0 : 1;
    put16(out_, 4, static_cast<unsigned>(width_));
    put16(out_, 6, static_cast<unsigned>(height_));
    put16(out_, 8, static_cast<unsigned>(strips_.size()));
    for (const Strip& s : strips_) encodeStrip(image, s, keyframe);
    put24(out_, 1, out_.size());
    ++frameIndex_;
    return {out_.data(), out_.size(), keyframe};
}

void CinepakEncoder::encodeStrip(const ImageRGBA8& image, const Strip& strip, bool keyframe) {
    const StripJob job{image.data(), recon_.data(), width_, strip.top, strip.rows, keyframe, options_.lambda};
    std::vector<Block> blocks = readBlocks(job);
    const TrainedCodebook v1Book = matchV1(blocks, options_.iterations);
    const TrainedCodebook v4Book = trainV4(blocks, job, options_.iterations);

    std::array<bool, 256> usedV1{}, usedV4{};
    for (Block& b : blocks) {
        if (!b.candidate) continue;
        chooseMode(b, v4Book, job);
        if (b.mode == Block::Mode::V1) usedV1[b.v1] = true;
        if (b.mode == Block::Mode::V4)
            for (std::uint8_t j : b.v4) usedV4[j] = true;
    }
    std::array<std::uint8_t, 256> v1Index{}, v4Index{};
    const std::vector<Entry> v1Entries = compact(v1Book, usedV1, v1Index);
    const std::vector<Entry> v4Entries = compact(v4Book, usedV4, v4Index);

    // Strip header: id, 24-bit size with the header, then top, left, bottom,
    // right relative to the strip (top 0 means "below the previous strip").
    const std::size_t start = out_.size();
    out_.resize(start + 12, 0);
    out_[start] = keyframe ? kStripIntra : kStripInter;
    put16(out_, start + 8, static_cast<unsigned>(strip.rows));
    put16(out_, start + 10, static_cast<unsigned>(width_));
    if (!v4Entries.empty()) writeCodebook(out_, kV4Codebook, v4Entries);
    if (!v1Entries.empty()) writeCodebook(out_, kV1Codebook, v1Entries);
    const std::uint8_t id = !keyframe ? kVectorsInter : v4Entries.empty() ? kVectorsV1Only : kVectorsIntra;
    writeVectors(out_, id, blocks, keyframe, v1Index, v4Index);
    put24(out_, start + 1, out_.size() - start);

    showDecoded(job, blocks, v1Book, v4Book);
}

}  // namespace cgem::encode::cinepak
