# Builds RotorLab's static site (scripts/build_site.sh → dist/) and publishes it on GitHub Pages.
# Turn it on under Settings → Pages → Source: "GitHub Actions". The site works from the project
# page's sub-path (https://USER.github.io/REPOSITORY/) and offline after the first visit.
name: Deploy the site to GitHub Pages

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

concurrency:
  group: pages
  cancel-in-progress: true

jobs:
  build:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - name: Rust with the wasm32 target
        run: |
          rustup toolchain install stable --profile minimal
          rustup target add wasm32-unknown-unknown
      - name: brotli (for the precompressed copies)
        run: sudo apt-get update -qq && sudo apt-get install -y -qq brotli
      - uses: actions/cache@v4
        with:
          path: |
            ~/.cargo/bin
            ~/.cargo/registry
            target
          key: site-${{ runner.os }}-${{ hashFiles('Cargo.lock') }}
      - name: Build dist/ (installs wasm-pack and wasm-bindgen-cli when missing)
        run: scripts/build_site.sh
      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
